#!/bin/sh
# Regenerates the README's images with the headless renderer (no display needed):
#   screenshots/update.sh [path/to/ghostlab]
# The binary defaults to $GHOSTLAB, then build/app/ghostlab. Every image is deterministic
# (fixed scenario seeds, fixed sizes, no multisampling), so re-running it changes nothing
# unless the renderer or the data changed.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-${GHOSTLAB:-$here/../build/app/ghostlab}}
[ -x "$bin" ] || { echo "update.sh: no ghostlab binary at $bin (build it, or pass its path)" >&2; exit 2; }
unset DISPLAY WAYLAND_DISPLAY
render() { out=$1; shift; "$bin" render "$@" -o "$here/$out" --size 960x600 --backend osmesa; echo "wrote screenshots/$out"; }

# The demo team in colour: ground-truth ghosts vivid in the colour of the robot they show.
render stereo-team-ghosts.png sim:lap-stereo:1 --view iso --color-by truth --point-size 1 --robots-at 6
# The laser team from above: ghosts, robots, sensor fans and trajectories.
render laser-team-top.png sim:lap-laser:1 --view top --color-by truth --point-size 3 --robots-at 5 --trajectories
# A filter's outcome against the truth: true/false positives and negatives.
render laser-position-filter.png sim:lap-laser:1 --view top --filter position --point-size 3
render stereo-frequency-filter.png sim:lap-stereo:1 --view iso --filter frequency --point-size 1
# Inside the room with the rotating-mirror team: what robot 0's scanner faces, by height.
render mirror-team-height.png sim:mirror-team:1 --view robot:0@3 --color-by height --point-size 2
# The whole window, rendered offscreen: the labeling tools at work (box tool, selection,
# Labels tab) from a UI state, and the Metrics panel after a replayed filter run.
render_ui() { out=$1; shift; "$bin" render "$@" --ui -o "$here/$out" --size 1280x800 --backend osmesa; echo "wrote screenshots/$out"; }
render_ui labeling-tools.png sim:lap-laser:1 --ui-state "$here/labeling-tools.ui-state.json"
render_ui metrics-panel.png sim:lap-laser:1 --play "$here/metrics-panel.jsonl"
# The Filters tab's parameter form: fd tuned from a UI state (changed values in colour),
# then Run pressed: the outcome of those parameters, as `ghostlab filter --params` gives it.
render_ui filters-panel.png sim:lap-laser:1 --play "$here/filters-panel.jsonl"
