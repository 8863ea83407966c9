#!/bin/sh
# Window mode (issue 15): under Xvfb, `explore --window --script` opens a GLFW window, shows the
# script's frames and closes at its end, and what the window shows (read back from its back buffer,
# --window-capture) equals script mode's frame of the same script within the golden tolerance
# (`vibrogas compare`, render/output/image_diff); a `size` line resizes the window with the frame.
# Then the interactive window starts, draws with its engine thread running, and quits on SIGTERM
# with 128 + 15; an inelastic collapse stops its world, not the window. Exit 77 (skipped) with the reason where no X server can start or this build has
# no window mode; VIBROGAS_REQUIRE_RENDER=1 makes a skip a failure.
# Usage: window_test.sh VIBROGAS_BINARY RUNFILE OUT_DIR HAS_WINDOW(ON/OFF)
set -eu
bin=$1
runfile=$2
out=$3
skip() {
    if [ "${VIBROGAS_REQUIRE_RENDER:-}" = 1 ]; then
        echo "FAIL (VIBROGAS_REQUIRE_RENDER=1): $1"
        exit 1
    fi
    echo "SKIPPED: $1"
    exit 77
}
case "${4:-OFF}" in ON | on | 1 | TRUE | true) ;; *) skip "built without window mode (install libglfw3-dev and reconfigure)" ;; esac
if [ -z "${VG_WINDOW_TEST_UNDER_XVFB:-}" ]; then
    command -v xvfb-run >/dev/null 2>&1 || skip "xvfb-run not found (install xvfb and xauth)"
    VG_WINDOW_TEST_UNDER_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x720x24" sh "$0" "$@"
fi

rm -rf "$out"
mkdir -p "$out/script" "$out/window"
cat >"$out/session.explore" <<'SCRIPT'
size 960x540
run 3
color temperature
click-pixel 716 432   # the panel's arrows checkbox, through ImGui
run 2
screenshot first
size 800x450          # the window follows the frame's size
trail 4
run 1
screenshot second
SCRIPT
"$bin" explore "$runfile" --script "$out/session.explore" --out "$out/script"
if ! "$bin" explore "$runfile" --script "$out/session.explore" --out "$out/window" --window --window-capture \
    >"$out/window.log" 2>&1; then
    cat "$out/window.log"
    grep -q "cannot open a window" "$out/window.log" && skip "no X server could start ($(tail -1 "$out/window.log"))"
    echo "FAIL: window mode with a script failed"
    exit 1
fi
grep -q "window open" "$out/window.log" || { echo "FAIL: the window never opened"; cat "$out/window.log"; exit 1; }
for shot in first second; do
    [ -f "$out/window/$shot.window.png" ] || { echo "FAIL: no $shot.window.png"; exit 1; }
    "$bin" compare "$out/script/$shot.png" "$out/window/$shot.window.png" --out "$out/diff-$shot" ||
        { echo "FAIL: the window's $shot frame differs from script mode's"; exit 1; }
done

# Interactive: the engine in its own thread, frames until a signal.
"$bin" explore "$runfile" --out "$out/window" >"$out/interactive.log" 2>&1 &
pid=$!
tries=0
until grep -q "window open" "$out/interactive.log"; do
    tries=$((tries + 1))
    if [ $tries -gt 300 ] || ! kill -0 $pid 2>/dev/null; then
        echo "FAIL: the interactive window did not open"
        cat "$out/interactive.log"
        kill $pid 2>/dev/null || true
        exit 1
    fi
    sleep 0.1
done
sleep 2
kill -TERM $pid
status=0
wait $pid || status=$?
[ $status -eq 143 ] || { echo "FAIL: the interactive window exited $status on SIGTERM, expected 143"; cat "$out/interactive.log"; exit 1; }

# An inelastic collapse (300 disks on a lattice, eta0 = 0.5, alpha = 0.3, periodic, seed 7: within a
# second) stops the world, not the window: it says so once on stderr, keeps drawing, and quits on SIGTERM.
"$bin" explore "$runfile" --out "$out/window" --set particles.n=300 --set box.eta0=0.5 --set restitution.alpha=0.3 \
    --set walls.kind=periodic --set initial.placement=lattice --set seed=7 >"$out/collapse.log" 2>&1 &
pid=$!
tries=0
until grep -q "the world stopped: .*inelastic collapse" "$out/collapse.log"; do
    tries=$((tries + 1))
    if [ $tries -gt 600 ] || ! kill -0 $pid 2>/dev/null; then
        echo "FAIL: the window did not report the collapse (or it exited)"
        cat "$out/collapse.log"
        kill $pid 2>/dev/null || true
        exit 1
    fi
    sleep 0.1
done
sleep 2
kill -0 $pid 2>/dev/null || { echo "FAIL: the window exited after the collapse"; cat "$out/collapse.log"; exit 1; }
kill -TERM $pid
status=0
wait $pid || status=$?
[ $status -eq 143 ] || { echo "FAIL: after the collapse the window exited $status on SIGTERM, expected 143"; cat "$out/collapse.log"; exit 1; }
[ "$(grep -c "the world stopped" "$out/collapse.log")" -eq 1 ] || { echo "FAIL: the collapse was not said once"; cat "$out/collapse.log"; exit 1; }
echo "window mode: the window's frames equal script mode's; the interactive window quit on SIGTERM; a collapse stopped the world, not the window"
