// SPDX-License-Identifier: MIT
// A gran::Frame as bytes, for the timeline's frames kept on disk (timeline_spill.hpp): every field, in a fixed
// order, little-endian as the machine writes it (the file never leaves the machine that wrote it: it lives in
// a temp folder for the app's lifetime). A field added to gran::Frame must be added here too, or a frame read
// back from disk would lack it (timeline_test compares every field after a round trip).
#pragma once

#include <stdexcept>
#include <vector>

#include "gran/core/frame.hpp"

namespace ui {

/// The frame's bytes (a magic word and a format version first).
std::vector<unsigned char> frameBytes(const gran::Frame& f);
/// The frame written by frameBytes. Throws std::runtime_error for bytes that are not one (truncated, another
/// format or version, trailing bytes).
gran::Frame frameFromBytes(const std::vector<unsigned char>& bytes);

}  // namespace ui
