#!/usr/bin/env bash
# Scale figures for docs/batch.md (not a test; run by hand, once, on a quiet machine if possible):
#   1. throughput in pairs/s of `lieshape distances` for 1, 2, 4, 8 shards (processes of one
#      thread each, run at once, then merged) and 1, 2, 4, 8 MPI ranks, on the thesis's 35 CMU
#      windows (595 pairs); the merged / MPI bytes are checked against the 1-shard run;
#   2. per-pair cost against clip length with the default (multi-resolution) DP and the exact DP
#      (two windows of L frames of the longest shared recording, L = 130 ... 4160), CPU time
#      minus the same run's loading cost; the default DP's model is linear in the common count M;
#   3. all-pairs time for N = 35, 200, 1000 clips: the 35 shared whole recordings of the thesis's
#      motions, then N clips built from all shared recordings (whole files, each cut to a random
#      window of 50-100 % of its length at a random offset, so every clip differs); N = 35 and 200
#      are timed in full (2 threads), N = 1000 is predicted from (2) and checked by timing one
#      cost-balanced shard whose share of the estimated cost the run prints; peak memory of the
#      process for loading N clips;
#   4. the projection for the whole CMU database from (2) and the shared recordings' lengths.
# Usage: scripts/batch-figures.sh [BUILD_DIR]   (needs ../shared/data/cmu; lieshape-mpi for MPI rows)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cli=$build/bin/lieshape
mpi=$build/bin/lieshape-mpi
data=$(cd ../shared/data/cmu && pwd)
work=$(mktemp -d /tmp/lieshape-batch-figures.XXXXXX)
trap 'rm -rf "$work"' EXIT
root_flag=""; [ "$(id -u)" = 0 ] && root_flag="--allow-run-as-root"
cpu() { /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$@" >/dev/null 2>"$work/err" || { cat "$work/err" >&2; exit 1; }
        read -r wall user sys rss < "$work/time"; }
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%F)"
echo "== 1. throughput, thesis manifest (595 pairs of 130-frame windows), $(nproc) cores"
thesis=$data/thesis_motions.tsv
for k in 1 2 4 8; do
  start=$(date +%s.%N)
  for i in $(seq 1 $k); do
    nice "$cli" distances --manifest "$thesis" --threads 1 --quiet --shard "$i/$k" --out "$work/s$i.part" &
  done
  wait
  "$cli" merge "$work"/s*.part --out "$work/shards$k.csv"
  t=$(echo "$(date +%s.%N) - $start" | bc)
  rm -f "$work"/s*.part
  cmp -s "$work/shards$k.csv" "$work/shards1.csv" || { echo "shards $k: bytes differ" >&2; exit 1; }
  echo "shards $k: $(printf %.2f "$t") s wall, $(echo "595 / $t" | bc -l | xargs printf %.1f) pairs/s"
done
if [ -x "$mpi" ] && command -v mpirun >/dev/null; then
  for k in 1 2 4 8; do
    cpu nice mpirun --oversubscribe $root_flag -np $k "$mpi" distances --manifest "$thesis" --out "$work/mpi$k.csv"
    cmp -s "$work/mpi$k.csv" "$work/shards1.csv" || { echo "mpi $k: bytes differ" >&2; exit 1; }
    echo "mpi ranks $k: $wall s wall, $(echo "595 / $wall" | bc -l | xargs printf %.1f) pairs/s, $(grep -o 'peak memory per rank.*' "$work/err")"
  done
fi

echo "== 2. per-pair cost against clip length (two windows of the longest shared recording)"
longest=$(awk -F'\t' 'NR>1 && $4>m {m=$4; f=$1} END {print f}' "$data/MANIFEST.tsv")
asf=$(dirname "$longest")/$(basename "$(dirname "$longest")").asf
mkdir -p "$work/len"
ln -sf "$data/$longest" "$work/len/a.amc"; ln -sf "$data/$longest" "$work/len/b.amc"
: > "$work/len/fit"
for L in 130 260 520 1040 2080 4160; do
  printf 'label\tamc\tasf\tstart\tend\nx\ta.amc\t%s\t0\t%d\nx\tb.amc\t%s\t%d\t%d\n' "$data/$asf" "$L" "$data/$asf" 600 $((600 + L)) > "$work/len/m.tsv"
  # Loading and preparing both clips without any pair (shard 2/2 of the one pair is empty).
  cpu "$cli" distances --manifest "$work/len/m.tsv" --threads 1 --quiet --shard 2/2 --out "$work/len/l.part"
  load=$(echo "$user + $sys" | bc)
  cpu "$cli" distances --manifest "$work/len/m.tsv" --threads 1 --quiet --out "$work/len/d.csv"
  pair=$(echo "$user + $sys - $load" | bc); prss=$rss
  cpu "$cli" distances --manifest "$work/len/m.tsv" --threads 1 --quiet --exact --out "$work/len/e.csv"
  exact=$(echo "$user + $sys - $load" | bc)
  d=$(sed -n 2p "$work/len/d.csv" | cut -d, -f3); e=$(sed -n 2p "$work/len/e.csv" | cut -d, -f3)
  echo "L $L: default DP $pair CPU-s per pair ($(echo "$pair / ($L - 1) * 10^6" | bc -l | xargs printf %.1f) us per segment, peak RSS $prss kB);" \
       "exact $exact CPU-s ($(echo "$exact / (($L - 1) * ($L - 1)) * 10^9" | bc -l | xargs printf %.1f) ns per (N-1)^2, peak RSS $rss kB); distance $d vs exact $e"
  echo "$L $pair $exact" >> "$work/len/fit"
done
# Per-segment cost of the default DP from the longest two lengths (where loading matters least);
# pairs of at most 257 samples are solved exactly (MultiresOptions::exact_below).
unit=$(tail -2 "$work/len/fit" | awk '{u += $2 / ($1 - 1); n++} END {printf "%.12f", u / n}')
unit_exact=$(sed -n 2p "$work/len/fit" | awk '{printf "%.12f", $3 / (($1 - 1) * ($1 - 1))}')
echo "per-pair cost model: $unit s x (M-1) for M > 257 samples, $unit_exact s x (M-1)^2 below (M = the pair's common count)"

echo "== 3. all-pairs time for N clips"
# units: the model's CPU-s summed over the pairs of a set of clip lengths (file "len", one per line).
predict() { awk -v u="$unit" -v ue="$unit_exact" '{len[++n] = $1} END {
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) { m = len[i] > len[j] ? len[i] : len[j]; s += (m <= 257) ? ue * (m - 1) * (m - 1) : u * (m - 1) }
    printf "%.1f", s }' "$1"; }
for N in 35 200 1000; do
  dir=$work/n$N; mkdir -p "$dir"
  if [ "$N" = 35 ]; then
    # The thesis's 35 motions at full length (whole files).
    awk -F'\t' -v data="$data" -v dir="$dir" 'NR == FNR {if (FNR > 1) f[$1] = $4; next}
      FNR == 1 {print "label\tamc\tasf\tstart\tend" > (dir "/m.tsv"); next}
      {printf "%s\t%s/%s\t%s/%s\t0\t%d\n", $1, data, $2, data, $3, f[$2] >> (dir "/m.tsv"); print f[$2] > (dir "/len")}' \
      "$data/MANIFEST.tsv" "$data/thesis_motions.tsv"
  else
    awk -F'\t' -v N="$N" -v data="$data" -v dir="$dir" 'BEGIN {srand(13)}
      NR > 1 && $4 >= 130 && $1 ~ /^subjects\/.*\.amc$/ {file[++n] = $1; frames[n] = $4}
      END {
        print "label\tamc\tasf\tstart\tend" > (dir "/m.tsv")
        for (k = 1; k <= N; ++k) {
          f = 1 + (k - 1) % n; F = frames[f]
          L = int(F * (0.5 + 0.5 * rand())); if (L < 2) L = 2; s = int(rand() * (F - L))
          np = split(file[f], p, "/"); name = sprintf("c%04d_%s", k, p[np])
          system("ln -sf " data "/" file[f] " " dir "/" name)
          asf = data "/" p[1] "/" p[2] "/" p[2] ".asf"
          printf "x\t%s\t%s\t%d\t%d\n", name, asf, s, s + L >> (dir "/m.tsv")
          print L > (dir "/len")
        }
      }' "$data/MANIFEST.tsv"
  fi
  pairs=$((N * (N - 1) / 2))
  predicted=$(predict "$dir/len")
  frames=$(awk '{s += $1} END {print s}' "$dir/len")
  echo "N $N: $pairs pairs, $frames frames, predicted $(printf %.0f "$predicted") CPU-s = $(echo "$predicted / 3600" | bc -l | xargs printf %.2f) CPU-h"
  # Loading alone (a shard of one pair or so): CPU and the process's peak memory.
  cpu nice "$cli" distances --manifest "$dir/m.tsv" --threads 1 --shard 1/1000000 --out "$dir/s0.part"
  load=$(echo "$user + $sys" | bc)
  echo "   loading $N clips: $load CPU-s, peak RSS $rss kB"
  if [ "$N" -le 200 ]; then
    cpu nice "$cli" distances --manifest "$dir/m.tsv" --threads 2 --quiet --out "$dir/d.csv"
    echo "   all pairs, 2 threads: $wall s wall, $(echo "$user + $sys" | bc) CPU-s, $(echo "$pairs / $wall" | bc -l | xargs printf %.1f) pairs/s, peak RSS $rss kB"
  else
    shards=$(echo "$predicted / 30" | bc); [ "$shards" -lt 1 ] && shards=1
    cpu nice "$cli" distances --manifest "$dir/m.tsv" --threads 1 --shard "1/$shards" --out "$dir/s.part"
    share=$(grep -o '[0-9.]*% of the estimated cost' "$work/err" | cut -d% -f1)
    pairs_s=$(echo "$user + $sys - $load" | bc)
    echo "   shard 1/$shards: $share% of the estimated cost in $pairs_s CPU-s of pairs -> all pairs ~ $(echo "$pairs_s * 100 / $share / 3600" | bc -l | xargs printf %.2f) CPU-h; peak RSS $rss kB"
  fi
done

echo "== 4. projection: whole CMU database (2,600 trials, lengths like the shared whole recordings)"
awk -F'\t' 'NR > 1 && $4 > 0 && $1 ~ /\.amc$/ {print $4}' "$data/MANIFEST.tsv" > "$work/lengths"
awk -v u="$unit" -v ue="$unit_exact" '{len[++n] = $1; tot += $1} END {
    for (i = 1; i <= n; ++i) for (j = 1; j <= n; ++j) { m = len[i] > len[j] ? len[i] : len[j]; s += (m <= 257) ? ue * (m - 1) * (m - 1) : u * (m - 1); c++ }
    e = s / c; pairs = 2600 * 2599 / 2; cpu = pairs * e
    printf "%d recordings, mean %.0f frames; E[cost of a pair] = %.4f CPU-s; 3.38e6 pairs = %.0f CPU-s = %.1f CPU-h\n", n, tot / n, e, cpu, cpu / 3600
    split("1x2 4x32 16x64", conf, " ")
    for (k = 1; k <= 3; ++k) { split(conf[k], kc, "x"); printf "  K = %d nodes x C = %d cores: %.2f h\n", kc[1], kc[2], cpu / 3600 / (kc[1] * kc[2]) }
  }' "$work/lengths"
