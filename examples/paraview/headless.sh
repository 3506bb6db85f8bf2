#!/usr/bin/env bash
# Runs a command (pvbatch ...) on an X display of its own, for machines without one:
#     examples/paraview/headless.sh pvbatch examples/paraview/render_run.py OUT/paraview ...
# Debian 12's ParaView renders through X only (--force-offscreen-rendering aborts), and
# `xvfb-run -a` guesses a display number that another X server may take first. Here Xvfb picks
# a free display itself (-displayfd: it claims the display's lock file, then reports it), so
# two runs at once, or another X server, cannot collide. -noreset: by default the server resets
# when its last client disconnects, and pvbatch's first connection (its display test) closing
# made the next one fail now and then ("bad X server connection"). The server stops with the command.
set -euo pipefail
if [ $# -eq 0 ]; then
  echo "usage: headless.sh COMMAND [ARGS...]" >&2
  exit 2
fi
command -v Xvfb >/dev/null || { echo "headless.sh: Xvfb not found (apt-get install xvfb)" >&2; exit 127; }
tmp=$(mktemp -d)
xvfb_pid=""
cleanup() {
  if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; wait "$xvfb_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 1 200); do  # up to 20 s for the server to start
  [ -s "$tmp/display" ] && break
  kill -0 "$xvfb_pid" 2>/dev/null || { echo "headless.sh: Xvfb failed:" >&2; cat "$tmp/xvfb.log" >&2; exit 1; }
  sleep 0.1
done
[ -s "$tmp/display" ] || { echo "headless.sh: Xvfb gave no display in 20 s" >&2; exit 1; }
display=$(tr -d '[:space:]' <"$tmp/display")
set +e
DISPLAY=":$display" "$@"
rc=$?
set -e
exit $rc
