#!/usr/bin/env bash
# make_corpus.sh CORPUS_WRITER OUT: the fuzz targets' seed corpora, OUT/<target>/.
# 1. ghostlab-fuzz-corpus (CORPUS_WRITER) writes a small simulated team in every format
#    the targets read (GhostLab's writers; PCL's for PCD and PLY).
# 2. Where the README's test command installed them (tests/node: `npm ci`), the formats'
#    reference writers add the same team as MCAP in the encodings GhostLab's writer does
#    not use (lz4, none, unchunked, no summary), and tests/ros/write_team_bag.py (ROS's
#    rosbag) adds ROS 1 bags of the team as robots record them (chunks plain, lz4, bz2).
# 3. tests/ros2/write_rosbag2.py (Python's sqlite3, and the zstd command) writes the team's
#    messages (OUT/.work/team.jsonl, from ghostlab-fuzz-corpus) as rosbag2 folders: one .db3,
#    split in two, zstd MESSAGE and zstd FILE. Each seed is the folder's metadata.yaml, then
#    a "\n#storage\n" line before each storage file (the rosbag2 target's input).
set -euo pipefail
writer=$1 out=$(realpath -m "$2")  # absolute: the reference writers run from their own folders
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
"$writer" "$out"
session="$out/.work/session"
node_dir="$here/../node"
if command -v node > /dev/null && [ -d "$node_dir/node_modules" ]; then
  for variant in "lz4:--compression lz4" "none:--compression none" "unchunked:--unchunked" \
                 "no-summary:--summary none" "robots:--as-robots --laserscan all --urdf"; do
    name=${variant%%:*} flags=${variant#*:}
    # shellcheck disable=SC2086
    (cd "$node_dir" && node write_team_mcap.mjs "$session" "$out/mcap/ref-$name.mcap" $flags > /dev/null)
  done
else
  echo "make_corpus.sh: tests/node has no node_modules (npm ci): the reference MCAP seeds are left out" >&2
fi
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3  # Debian's, with python3-rosbag (not a pyenv's)
if [ -d "$out/ros_bag" ] && "$py" -c "import rosbag" 2> /dev/null; then
  for compression in none lz4 bz2; do  # (as `rosbag record`, `--lz4` and `--bz2` write chunks)
    name=robots; [ "$compression" = none ] || name=$compression
    "$py" "$here/../ros/write_team_bag.py" "$session" "$out/ros_bag/ref-$name.bag" --laserscan all --urdf \
      --compression "$compression" > /dev/null
  done
fi
if [ -f "$out/.work/team.jsonl" ]; then
  mkdir -p "$out/rosbag2"
  for variant in "one:" "split:--files 2" "message-zstd:--compress-messages" "file-zstd:--compress-files"; do
    name=${variant%%:*} flags=${variant#*:} bag="$out/.work/rosbag2-$name/bag"
    # shellcheck disable=SC2086
    "$py" "$here/../ros2/write_rosbag2.py" "$out/.work/team.jsonl" "$bag" $flags > /dev/null
    {
      cat "$bag/metadata.yaml"
      for f in $(awk '/^  relative_file_paths:/ { on = 1; next } on && /^    - / { print $2; next } { on = 0 }' "$bag/metadata.yaml"); do
        printf '\n#storage\n'
        cat "$bag/$f"
      done
    } > "$out/rosbag2/$name"
  done
fi
echo "seed corpora: $(find "$out" -path "$out/.work" -prune -o -type f -print | wc -l) files under $out"
