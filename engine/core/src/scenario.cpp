// SPDX-License-Identifier: MIT
// Scenario files: strict JSON. Every key is known, every value typed and range-checked (by
// SimParams::validate), and every error names the key.
#include "gran/core/scenario.hpp"

#include "gran/core/restitution.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace gran {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw ValidationError("scenario key '" + key + "': " + what);
}

const char* typeName(const json& v) { return v.type_name(); }

double number(const json& v, const std::string& key) {
  if (!v.is_number()) bad(key, std::string("expected a number, got ") + typeName(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(key, "expected a finite number");
  return d;
}

long long integer(const json& v, const std::string& key, long long lo, long long hi) {
  const double d = number(v, key);
  if (d != std::floor(d)) bad(key, "expected an integer, got " + v.dump());
  if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
    bad(key, v.dump() + " is out of range: allowed [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<long long>(d);
}

bool boolean(const json& v, const std::string& key) {
  if (!v.is_boolean()) bad(key, std::string("expected true or false, got ") + typeName(v));
  return v.get<bool>();
}

template <class E>
E choice(const json& v, const std::string& key, const std::vector<std::pair<const char*, E>>& options) {
  std::string allowed;
  for (const auto& [name, e] : options) allowed += std::string(allowed.empty() ? "" : ", ") + name;
  if (!v.is_string()) bad(key, std::string("expected one of ") + allowed + ", got " + typeName(v));
  for (const auto& [name, e] : options)
    if (v.get<std::string>() == name) return e;
  bad(key, "'" + v.get<std::string>() + "' is not one of " + allowed);
}

using Handlers = std::map<std::string, std::function<void(const json&, const std::string&)>>;

void object(const json& v, const std::string& prefix, const Handlers& h) {
  if (!v.is_object())
    bad(prefix.empty() ? "(top level)" : prefix, std::string("expected an object, got ") + typeName(v));
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    const auto f = h.find(it.key());
    if (f == h.end()) {
      std::string known;
      for (const auto& [k, fn] : h) known += (known.empty() ? "" : ", ") + k;
      bad(key, "unknown key (known here: " + known + ")");
    }
    f->second(it.value(), key);
  }
}

const std::vector<std::pair<const char*, Scheme>> kSchemes = {
    {"gear6", Scheme::Gear6}, {"gear6-pec2", Scheme::Gear6PEC2}, {"verlet", Scheme::VelocityVerlet}};
const std::vector<std::pair<const char*, Inertia>> kInertia = {{"disk", Inertia::Disk}, {"sphere", Inertia::Sphere}};
const std::vector<std::pair<const char*, RotationConvention>> kRotation = {
    {"sum", RotationConvention::Sum}, {"paper_literal", RotationConvention::PaperLiteral}};
const std::vector<std::pair<const char*, LeverArm>> kLever = {{"radius", LeverArm::Radius},
                                                              {"contact_point", LeverArm::ContactPoint}};
const std::vector<std::pair<const char*, BedMassRule>> kBedMass = {{"literal", BedMassRule::Literal},
                                                                   {"physical", BedMassRule::Physical}};

// Where the parser is, as a key path ("particles[3].x"), and the keys seen in each open object: nlohmann's
// DOM parser keeps the last of duplicate keys silently and its errors name no key (issue 11, class 4).
class KeyTracker {
public:
  bool event(json::parse_event_t e, const json& parsed) {
    using E = json::parse_event_t;
    switch (e) {
      case E::object_start: m_frames.push_back({false, 0, {}, {}}); break;
      case E::array_start: m_frames.push_back({true, 0, {}, {}}); break;
      case E::key: {
        auto& f = m_frames.back();
        f.key = parsed.get<std::string>();
        if (std::find(f.seen.begin(), f.seen.end(), f.key) != f.seen.end())
          bad(path(), "duplicate key (a JSON object holds each key once; which value was meant is unknown)");
        f.seen.push_back(f.key);
        break;
      }
      case E::object_end:
      case E::array_end:
        m_frames.pop_back();
        next();
        break;
      case E::value: next(); break;
    }
    return true;
  }
  /// The key path of the value being read; "(top level)" outside any object.
  std::string path() const {
    std::string p;
    for (const auto& f : m_frames) {
      if (f.array)
        p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty())
        p += (p.empty() ? "" : ".") + f.key;
    }
    return p.empty() ? "(top level)" : p;
  }

private:
  void next() {
    if (!m_frames.empty() && m_frames.back().array) ++m_frames.back().index;
  }
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
    std::vector<std::string> seen;
  };
  std::vector<Frame> m_frames;
};

// nlohmann's messages start with "[json.exception.parse_error.101] "; the rest (line, column, reason) is kept.
std::string plainJsonError(const char* what) {
  std::string m = what;
  const auto close = m.find("] ");
  return m.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? m.substr(close + 2) : m;
}

json parseStrictJson(const std::string& text) {
  KeyTracker keys;
  try {
    return json::parse(text, [&](int, json::parse_event_t e, json& parsed) { return keys.event(e, parsed); });
  } catch (const json::out_of_range& e) {
    // 406: a number beyond the range of a double, e.g. 1e999.
    bad(keys.path(), "the number is out of range of a double (" + plainJsonError(e.what()) + ")");
  } catch (const json::exception& e) {
    throw ValidationError("scenario: not valid JSON (near key '" + keys.path() + "'): " + plainJsonError(e.what()));
  }
}

}  // namespace

SimParams parseScenario(const std::string& text, const SimParams& base) {
  const json root = parseStrictJson(text);
  SimParams p = base;
  int declaredVersion = 0;  // 0: not given
  std::string v2Key;        // the first version-2 key met, for the message when the file says version 1
  auto num = [](double& dst) { return [&dst](const json& v, const std::string& k) { dst = number(v, k); }; };
  auto flag = [](bool& dst) { return [&dst](const json& v, const std::string& k) { dst = boolean(v, k); }; };
  Handlers contact = {
      {"k_n", num(p.contact.kN)},
      {"gamma_n", num(p.contact.gammaN)},
      {"gamma_s", num(p.contact.gammaS)},
      {"mu", num(p.contact.mu)},
      {"clamp_normal", flag(p.contact.clampNormal)},
      {"rotation", [&](const json& v, const std::string& k) { p.contact.rotation = choice(v, k, kRotation); }},
      {"lever_arm", [&](const json& v, const std::string& k) { p.contact.leverArm = choice(v, k, kLever); }},
      {"bed_mass", [&](const json& v, const std::string& k) { p.contact.bedMass = choice(v, k, kBedMass); }},
      {"restitution", num(p.contact.restitution)},
      {"restitution_speed", num(p.contact.restitutionSpeed)},
  };
  Handlers bed = {
      {"enabled", flag(p.bed.enabled)},
      {"kind",
       [&](const json& v, const std::string& k) {
         p.bed.roughness = choice<double>(v, k, {{"smooth", 0.0}, {"rough", 1.0}});
       }},
      {"roughness", num(p.bed.roughness)},
      {"radius_ratio", num(p.bed.radiusRatio)},
      {"draw_length", flag(p.bed.drawLength)},
  };
  Handlers init = {{"spacing", num(p.init.spacing)}, {"jitter", num(p.init.jitter)}};
  Handlers cluster = {
      {"enabled", flag(p.cluster.enabled)},
      {"lambda", num(p.cluster.lambda)},
      {"persistence", num(p.cluster.persistence)},
      {"check_interval", num(p.cluster.checkInterval)},
      {"min_size",
       [&](const json& v, const std::string& k) {
         p.cluster.minClusterSize = static_cast<int>(integer(v, k, 2, 1 << 30));
       }},
  };
  Handlers guard = {{"max_overlap", num(p.guard.maxOverlap)},
                    {"energy_jump_factor", num(p.guard.energyJumpFactor)},
                    {"energy_jump_window", num(p.guard.energyJumpWindow)},
                    {"energy_balance", num(p.guard.energyBalance)}};
  Handlers profile = {{"bin_width", num(p.profile.binWidth)},
                      {"window", num(p.profile.window)},
                      {"sample_interval", num(p.profile.sampleInterval)}};
  Handlers top = {
      {"format",
       [](const json& v, const std::string& k) {
         if (!v.is_string() || v.get<std::string>() != "chute-scenario") bad(k, "expected \"chute-scenario\"");
       }},
      // Version 2 added walls, obstacles and the particles' mass, inertia and fixed_rotation; version 1 reads as
      // before.
      {"version",
       [&](const json& v, const std::string& k) { declaredVersion = static_cast<int>(integer(v, k, 1, 2)); }},
      {"name",
       [](const json& v, const std::string& k) {
         if (!v.is_string()) bad(k, "expected a string");
       }},
      {"description",
       [](const json& v, const std::string& k) {
         if (!v.is_string()) bad(k, "expected a string");
       }},
      {"n", [&](const json& v, const std::string& k) { p.n = static_cast<int>(integer(v, k, 1, 5'000'000)); }},
      {"radius", num(p.radius)},
      {"mass", num(p.mass)},
      {"gravity", num(p.gravity)},
      {"angle_deg", [&](const json& v, const std::string& k) { p.angle = number(v, k) * M_PI / 180.0; }},
      {"length", num(p.length)},
      {"inertia", [&](const json& v, const std::string& k) { p.inertia = choice(v, k, kInertia); }},
      {"contact", [&](const json& v, const std::string& k) { object(v, k, contact); }},
      {"bed", [&](const json& v, const std::string& k) { object(v, k, bed); }},
      {"init", [&](const json& v, const std::string& k) { object(v, k, init); }},
      {"scheme", [&](const json& v, const std::string& k) { p.scheme = choice(v, k, kSchemes); }},
      {"dt", num(p.dt)},
      {"allow_unstable_dt", flag(p.allowUnstableDt)},
      {"skin", num(p.skin)},
      {"threads", [&](const json& v, const std::string& k) { p.threads = static_cast<int>(integer(v, k, 1, 256)); }},
      {"cluster", [&](const json& v, const std::string& k) { object(v, k, cluster); }},
      {"guard", [&](const json& v, const std::string& k) { object(v, k, guard); }},
      {"profile", [&](const json& v, const std::string& k) { object(v, k, profile); }},
      {"seed",
       [&](const json& v, const std::string& k) {
         if (v.is_number_unsigned())
           p.seed = v.get<std::uint64_t>();
         else
           p.seed = static_cast<std::uint64_t>(integer(v, k, 0, 9007199254740991LL));
       }},
      // Written by scenarioToJson for the reader (gamma_n and e side by side); recomputed, never an input.
      {"derived",
       [](const json& v, const std::string& k) {
         if (!v.is_object()) bad(k, "expected an object");
       }},
      // Written by the io layer (gran/io/scenario_file.hpp): the program, git commit and build type that wrote
      // the file (issue 12). Information about the file, never an input.
      {"provenance",
       [](const json& v, const std::string& k) {
         if (!v.is_object()) bad(k, "expected an object");
       }},
      {"particles",
       [&](const json& v, const std::string& k) {
         if (!v.is_array()) bad(k, std::string("expected an array of particles, got ") + typeName(v));
         if (v.empty())
           bad(k,
               "the list is empty: give at least one particle, or leave the key out to generate the lattice of n "
               "disks");
         p.particles.clear();
         for (std::size_t i = 0; i < v.size(); ++i) {
           ParticleInit q;
           Handlers h = {{"x", num(q.x)},         {"z", num(q.z)},           {"vx", num(q.vx)},       {"vz", num(q.vz)},
                         {"omega", num(q.omega)}, {"radius", num(q.radius)}, {"fixed", flag(q.fixed)}};
           const std::string key = k + "[" + std::to_string(i) + "]";
           auto v2 = [&](auto inner) {
             return [&, inner](const json& val, const std::string& kk) {
               if (v2Key.empty()) v2Key = kk;
               inner(val, kk);
             };
           };
           h["mass"] = v2(num(q.mass));
           h["inertia"] = v2(num(q.inertia));
           h["fixed_rotation"] = v2(flag(q.fixedRotation));
           object(v[i], key, h);
           if (!v[i].contains("x") || !v[i].contains("z")) bad(key, "needs at least \"x\" and \"z\"");
           p.particles.push_back(q);
         }
       }},
  };
  top["walls"] = [&](const json& v, const std::string& k) {
    if (v2Key.empty()) v2Key = k;
    if (!v.is_array()) bad(k, std::string("expected an array of walls, got ") + typeName(v));
    p.walls.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      WallParams w;
      const std::string key = k + "[" + std::to_string(i) + "]";
      Handlers h = {{"z", num(w.z)}, {"normal", [&](const json& val, const std::string& kk) {
                                        w.normal = static_cast<int>(integer(val, kk, -1, 1));
                                        if (w.normal == 0)
                                          bad(kk, "0 is not allowed: +1 (flow above the wall) or -1 (flow below it)");
                                      }}};
      object(v[i], key, h);
      if (!v[i].contains("z")) bad(key, "needs \"z\" (the height of the wall's surface)");
      p.walls.push_back(w);
    }
  };
  top["obstacles"] = [&](const json& v, const std::string& k) {
    if (v2Key.empty()) v2Key = k;
    if (!v.is_array()) bad(k, std::string("expected an array of obstacles, got ") + typeName(v));
    p.obstacles.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      ObstacleParams o;
      const std::string key = k + "[" + std::to_string(i) + "]";
      Handlers h = {{"x", num(o.x)}, {"z", num(o.z)}, {"radius", num(o.radius)}};
      object(v[i], key, h);
      if (!v[i].contains("x") || !v[i].contains("z")) bad(key, "needs at least \"x\" and \"z\"");
      p.obstacles.push_back(o);
    }
  };
  object(root, "", top);
  if (declaredVersion == 1 && !v2Key.empty())
    bad(v2Key,
        "needs \"version\": 2 (version 1 scenarios have no walls, no obstacles and no per-particle mass, inertia "
        "or fixed_rotation)");
  // contact.restitution is an alternative input to contact.gamma_n (issue 16): one of the two, not both.
  if (root.contains("contact") && root["contact"].is_object()) {
    const json& c = root["contact"];
    if (c.contains("restitution") && c.contains("gamma_n"))
      bad("contact.restitution", "give contact.gamma_n or contact.restitution, not both");
    if (c.contains("gamma_n")) p.contact.restitution = std::nan("");
  }
  p.validate();
  applyRestitution(p);
  p.validate();
  return p;
}

SimParams loadScenario(const std::string& path, const SimParams& base) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ValidationError("scenario file '" + path + "' is a folder, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open scenario file '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read scenario file '" + path + "': " + std::strerror(errno));
  try {
    return parseScenario(ss.str(), base);
  } catch (const ValidationError& e) {
    throw ValidationError(path + ": " + e.what());
  }
}

std::string scenarioToJson(const SimParams& p, int indent) {
  json j;
  j["format"] = "chute-scenario";
  j["version"] = p.scenarioVersion();
  j["n"] = p.n;
  j["radius"] = p.radius;
  j["mass"] = p.mass;
  j["gravity"] = p.gravity;
  j["angle_deg"] = p.angle * 180.0 / M_PI;
  j["length"] = p.length;
  j["inertia"] = toString(p.inertia);
  j["contact"] = {{"k_n", p.contact.kN},
                  {"gamma_s", p.contact.gammaS},
                  {"mu", p.contact.mu},
                  {"clamp_normal", p.contact.clampNormal},
                  {"rotation", toString(p.contact.rotation)},
                  {"lever_arm", toString(p.contact.leverArm)},
                  {"bed_mass", toString(p.contact.bedMass)}};
  if (std::isfinite(p.contact.restitution)) {
    j["contact"]["restitution"] = p.contact.restitution;
    if (p.contact.restitutionSpeed > 0) j["contact"]["restitution_speed"] = p.contact.restitutionSpeed;
  } else {
    j["contact"]["gamma_n"] = p.contact.gammaN;
  }
  j["bed"] = {{"enabled", p.bed.enabled},
              {"roughness", p.bed.roughness},
              {"radius_ratio", p.bed.radiusRatio},
              {"draw_length", p.bed.drawLength}};
  j["init"] = {{"spacing", p.init.spacing}, {"jitter", p.init.jitter}};
  j["scheme"] = toString(p.scheme);
  j["dt"] = p.dt;
  j["allow_unstable_dt"] = p.allowUnstableDt;
  j["skin"] = p.skin;
  j["threads"] = p.threads;
  j["cluster"] = {{"enabled", p.cluster.enabled},
                  {"lambda", p.cluster.lambda},
                  {"persistence", p.cluster.persistence},
                  {"check_interval", p.cluster.checkInterval},
                  {"min_size", p.cluster.minClusterSize}};
  j["guard"] = {{"max_overlap", p.guard.maxOverlap},
                {"energy_jump_factor", p.guard.energyJumpFactor},
                {"energy_jump_window", p.guard.energyJumpWindow},
                {"energy_balance", p.guard.energyBalance}};
  j["profile"] = {
      {"bin_width", p.profile.binWidth}, {"window", p.profile.window}, {"sample_interval", p.profile.sampleInterval}};
  j["seed"] = p.seed;
  if (!p.walls.empty()) {
    j["walls"] = json::array();
    for (const auto& w : p.walls) j["walls"].push_back({{"z", w.z}, {"normal", w.normal}});
  }
  if (!p.obstacles.empty()) {
    j["obstacles"] = json::array();
    for (const auto& o : p.obstacles) j["obstacles"].push_back({{"x", o.x}, {"z", o.z}, {"radius", o.radius}});
  }
  // Both forms of the normal damping, whichever was the input (gran/core/restitution.hpp).
  j["derived"] = {
      {"gamma_n", p.contact.gammaN}, {"restitution", restitutionOf(p)}, {"restitution_speed", restitutionSpeed(p)}};
  std::string text = j.dump(indent);
  if (p.particles.empty()) return text;
  // The particle list is written directly, one compact object per line: a JSON DOM of a million particles
  // would take about a gigabyte.
  std::string arr = indent >= 0 ? ",\n" + std::string(static_cast<std::size_t>(indent), ' ') + "\"particles\": [\n"
                                : std::string(",\"particles\":[");
  arr.reserve(arr.size() + p.particles.size() * 120);
  char buf[512], body[160];
  for (std::size_t i = 0; i < p.particles.size(); ++i) {
    const auto& q = p.particles[i];
    // The version-2 keys only where given, so a version-1 particle line is unchanged.
    body[0] = '\0';
    if (q.hasBody())
      std::snprintf(body, sizeof body, ", \"mass\": %.17g, \"inertia\": %.17g, \"fixed_rotation\": %s", q.mass,
                    q.inertia, q.fixedRotation ? "true" : "false");
    std::snprintf(buf, sizeof buf,
                  "%s{\"x\": %.17g, \"z\": %.17g, \"vx\": %.17g, \"vz\": %.17g, \"omega\": %.17g, \"radius\": "
                  "%.17g, \"fixed\": %s%s}%s",
                  indent >= 0 ? std::string(static_cast<std::size_t>(2 * indent), ' ').c_str() : "", q.x, q.z, q.vx,
                  q.vz, q.omega, q.radius, q.fixed ? "true" : "false", body,
                  i + 1 < p.particles.size() ? (indent >= 0 ? ",\n" : ",") : (indent >= 0 ? "\n" : ""));
    arr += buf;
  }
  arr += indent >= 0 ? std::string(static_cast<std::size_t>(indent), ' ') + "]\n}" : "]}";
  const auto close = text.rfind('}');
  // Drop the closing brace (and the newline before it when indented), then append the array and the brace.
  std::size_t cut = close;
  while (cut > 0 && (text[cut - 1] == '\n' || text[cut - 1] == ' ')) --cut;
  return text.substr(0, cut) + arr;
}

}  // namespace gran
