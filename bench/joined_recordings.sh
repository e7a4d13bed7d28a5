#!/usr/bin/env bash
# Recordings longer than any shared clip, for the accuracy of the multi-resolution DP above its
# full band (docs/benchmarks.md, "Recordings over 68 s"). Joins the whole CMU clips of one subject
# (frames renumbered from 1) into OUT/SS/SS_all.amc, links the shared clips beside them and writes
# OUT/MANIFEST.tsv for bench/multires_accuracy. The files stay in OUT (never in the project):
#   13_all: 13_17 13_18 13_11 13_13 13_19 13_32   9,456 frames  (tuning)
#   14_all: 14_02 14_21 14_22 14_23                9,178 frames  (tuning)
#   16_all: all of subject 16's clips, twice       11,308 frames (held out)
#   35_all: all of subject 35's clips, six times   9,924 frames  (held out)
# At 30 samples per second these are 2,295 to 2,828 samples: above full_below (2,048 segments).
#
#   bench/joined_recordings.sh OUT [SHARED_CMU_DIR]
#   build/bench/multires_accuracy OUT/MANIFEST.tsv --threads 2 --verbose > exact.log
#   build/bench/multires_accuracy OUT/MANIFEST.tsv --coarsest 256 --reference exact.log
set -euo pipefail
out=${1:?usage: joined_recordings.sh OUT [SHARED_CMU_DIR]}
here=$(cd "$(dirname "$0")/.." && pwd)
cmu=${2:-$here/../shared/data/cmu}/subjects
[ -d "$cmu" ] || { echo "joined_recordings.sh: no CMU clips at $cmu" >&2; exit 1; }
mkdir -p "$out"
join() {  # OUT.amc A.amc B.amc ...: the first file's header, every file's frames
  local dest=$1; shift
  awk '{ sub(/\r$/, "") } FNR == 1 { file++ }
       /^[#:]/ { if (file == 1) print; next }
       /^[0-9]+$/ { print ++n; next }
       { print }' "$@" > "$dest"
}
for s in 02 13 14 16 17 35; do
  mkdir -p "$out/$s"
  ln -sf "$cmu/$s/$s.asf" "$cmu/$s/"*.amc "$out/$s/"
done
join "$out/13/13_all.amc" "$cmu"/13/13_{17,18,11,13,19,32}.amc
join "$out/14/14_all.amc" "$cmu"/14/14_{02,21,22,23}.amc
join "$out/16/16_all.amc" "$cmu"/16/16_*.amc "$cmu"/16/16_*.amc
join "$out/35/35_all.amc" $(for k in 1 2 3 4 5 6; do echo "$cmu"/35/35_*.amc; done)
(echo file; cd "$out" && ls -- */*.amc) > "$out/MANIFEST.tsv"
for f in "$out"/*/*_all.amc; do echo "$f: $(grep -c '^[0-9]*$' "$f") frames"; done
