#!/usr/bin/env bash
# GUI stress (not in CI; docs/RELIABILITY.md records the results): chute-gui under a virtual X server receives
# random commands for DURATION seconds, as a keyboard-only user would give them: its shortcuts (play/pause, step,
# N steps, reset, angle up/down, faster/slower, seams, tilt, fit, zoom, presentation mode, colour modes, the
# snapshot dialog and the user guide, dismissed), values typed into the fields reached with Tab (roughness, dt, N,
# angle, ... whatever the focus lands on; valid, out-of-range and garbage values), the menus walked with Alt and
# the arrow keys (Simulation, View, Export, Explore, Reproduce, Help: every command without a shortcut, figure
# runs included), presets from File > New from preset, and scenario files opened with Ctrl+O (valid, corrupt,
# missing). It must neither crash nor, in a sanitizer build, report anything. It first checks that its keys
# arrive (F1 must open a window), and fails if they do not. Build the GUI with the `asan` preset for the
# sanitizer run: CHUTE_GUI=build/asan/app/chute-gui scripts/gui_stress.sh 600
# Usage: scripts/gui_stress.sh [DURATION_S=600] [SEED=1]
set -euo pipefail
cd "$(dirname "$0")/.."
DURATION=${1:-600}
SEED=${2:-1}
GUI=${CHUTE_GUI:-build/asan/app/chute-gui}
[ -x "$GUI" ] || { echo "gui_stress: $GUI not built" >&2; exit 1; }
command -v xdotool >/dev/null || { echo "gui_stress: needs xdotool" >&2; exit 1; }
LOG=${STRESS_LOG:-out/gui_stress.log}
mkdir -p "$(dirname "$LOG")"
# Files for File > Open scenario: a valid scenario, a corrupt one and one that is out of range.
FILES=$(mktemp -d)
trap 'rm -rf "$FILES"' EXIT
echo '{"n": 150, "angle_deg": 24}' > "$FILES/good.json"
echo '{"n": 150, "angle_deg": ' > "$FILES/corrupt.json"
echo '{"n": 150, "angle_deg": 400}' > "$FILES/range.json"
export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
  set -u
  "'"$GUI"'" --preset demo --size 1400x900 >"'"$LOG"'" 2>&1 &
  gui=$!
  main=""
  for _ in $(seq 60); do
    main=$(xdotool search --pid $gui --onlyvisible --name "granular flow" 2>/dev/null | head -1 || true)
    [ -n "$main" ] && break
    sleep 1
  done
  [ -n "$main" ] || { echo "gui_stress: no chute-gui window after 60 s" >&2; kill $gui; exit 1; }
  # Keys go through XTEST to the focused window: without a window manager nothing gives the window focus, and
  # events sent to a window (xdotool key --window, XSendEvent) are ignored by Qt, so focus it first.
  # The windows at start (the main window and the GL view'"'"'s native window); any other visible window is a
  # dialog a key opened (a modal one blocks the main window): it is focused and sent Escape first.
  sleep 5
  base=" $(xdotool search --pid $gui --onlyvisible 2>/dev/null | tr "\n" " ") "
  dialogs() { for w in $(xdotool search --pid $gui --onlyvisible 2>/dev/null); do
                case "$base" in *" $w "*) ;; *) echo "$w" ;; esac; done; }
  closed=0
  focus() {
    for w in $(dialogs); do
      xdotool windowfocus --sync "$w" 2>/dev/null && xdotool key Escape 2>/dev/null || true
      closed=$((closed + 1))
    done
    xdotool windowfocus --sync "$main" 2>/dev/null || true
  }
  # The keys must be seen to arrive: F1 opens the user guide (a new window), Escape closes it.
  focus
  xdotool key F1
  sleep 3
  [ -n "$(dialogs)" ] || { echo "gui_stress: keys do not reach chute-gui (F1 opened no window)" >&2; kill $gui; exit 1; }
  focus
  sleep 1
  [ -z "$(dialogs)" ] || { echo "gui_stress: Escape did not close the user guide" >&2; kill $gui; exit 1; }
  closed=0
  RANDOM='"$SEED"'
  : > "'"$LOG"'.keys"  # one line per command: number, key, dialogs closed so far
  # play/pause, step, N steps, reset, angle +-1, faster/slower, seams, tilt, fit, zoom in/out, presentation
  # mode, colour modes, sticks, bold clusters, the PNG snapshot dialog and the user guide (both dismissed by a
  # later Escape, or by the next focus).
  # FIELD, MENU, PRESET and OPEN are compound commands (below).
  keys=(space Right shift+Right ctrl+r ctrl+Up ctrl+Down plus minus g t f ctrl+plus ctrl+minus F11 Escape
        1 2 3 4 v b ctrl+e F1 Escape Escape FIELD FIELD FIELD FIELD MENU MENU MENU PRESET OPEN)
  values=(0.3 0.75 25 -3 1e9 abc 0 2.5e-5 400 1e-3 60 "" 1,5)
  menus=(alt+s alt+v alt+e alt+r alt+h)  # not File: its last entry quits
  files=(good.json corrupt.json range.json missing.json)
  downs() { for _ in $(seq "$1"); do xdotool key Down 2>/dev/null || true; done; }
  end=$(( $(date +%s) + '"$DURATION"' ))
  n=0
  while [ "$(date +%s)" -lt "$end" ]; do
    kill -0 $gui 2>/dev/null || { echo "gui_stress: chute-gui died after $n commands" >&2; exit 1; }
    focus
    key=${keys[RANDOM % ${#keys[@]}]}
    case "$key" in
      FIELD)  # Tab to some field, type a value key by key, apply it with Enter (or leave it with Escape)
        for _ in $(seq $((1 + RANDOM % 40))); do xdotool key Tab 2>/dev/null || true; done
        v=${values[RANDOM % ${#values[@]}]}
        xdotool key ctrl+a 2>/dev/null || true
        [ -n "$v" ] && { xdotool type --delay 40 "$v" 2>/dev/null || true; }
        if [ $((RANDOM % 4)) -eq 0 ]; then xdotool key Escape; else xdotool key Return; fi 2>/dev/null || true
        key="FIELD:$v" ;;
      MENU)  # open a menu with its Alt mnemonic and trigger its k-th entry (submenus opened with Right)
        m=${menus[RANDOM % ${#menus[@]}]}
        k=$((RANDOM % 22))
        xdotool key "$m" 2>/dev/null || true
        sleep 0.3
        downs $k
        xdotool key Right Return 2>/dev/null || true
        key="MENU:$m:$k" ;;
      PRESET)  # File > New from preset > k-th preset
        k=$((RANDOM % 16))
        xdotool key alt+f 2>/dev/null || true
        sleep 0.3
        xdotool key Right 2>/dev/null || true
        downs $k
        xdotool key Return 2>/dev/null || true
        key="PRESET:$k" ;;
      OPEN)  # File > Open scenario: the file name typed into the dialog
        f=${files[RANDOM % ${#files[@]}]}
        xdotool key ctrl+o 2>/dev/null || true
        sleep 1
        xdotool type --delay 20 "'"$FILES"'/$f" 2>/dev/null || true
        xdotool key Return 2>/dev/null || true
        key="OPEN:$f" ;;
      *) xdotool key "$key" 2>/dev/null || true ;;
    esac
    echo "$n $key $closed" >> "'"$LOG"'.keys"
    # STRESS_SHOTS=DIR: a screenshot every 20 commands, to see afterwards what the keys did.
    if [ -n "'"${STRESS_SHOTS:-}"'" ] && [ $((n % 20)) -eq 0 ]; then
      ffmpeg -loglevel error -y -f x11grab -video_size 1600x1000 -i "$DISPLAY" -frames:v 1 "'"${STRESS_SHOTS:-}"'/$n.png" || true
    fi
    n=$((n + 1))
    sleep 0.$((RANDOM % 5))
  done
  kill -0 $gui || { echo "gui_stress: chute-gui died" >&2; exit 1; }
  # A dialog can open another one (a file dialog its "File not found" box): close them all before quitting.
  for _ in $(seq 10); do focus; sleep 1; [ -z "$(dialogs)" ] && break; done
  xdotool key ctrl+q
  for _ in $(seq 30); do kill -0 $gui 2>/dev/null || break; sleep 1; done
  if kill -0 $gui 2>/dev/null; then
    echo "gui_stress: chute-gui did not quit on Ctrl+Q within 30 s; its windows:" >&2
    for w in $(xdotool search --pid $gui --onlyvisible 2>/dev/null); do echo "  $w $(xdotool getwindowname $w)" >&2; done
    kill $gui
  fi
  wait $gui; rc=$?
  echo "gui_stress: $n commands ($closed dialogs closed), exit $rc"
  exit $rc
'
if grep -E "ERROR: AddressSanitizer|runtime error|SUMMARY: " "$LOG"; then
  echo "gui_stress: sanitizer report in $LOG" >&2
  exit 1
fi
echo "gui_stress: no sanitizer report ($LOG)"
