#!/bin/sh
# SPDX-License-Identifier: MIT
# Runs the packer benchmarks one after another and writes bench/bench_packer_results.csv and
# bench/bench_packer_replay.csv.
# Usage: bench/bench_packer_run.sh [build folder]   (default build-packer)
set -e
build=${1:-build-packer}
here=$(dirname "$0")
out=$here/bench_packer_results.csv
replays=$here/bench_packer_replay.csv
bin=$build/bench/bench_packer
state=$(mktemp -d)
trap 'rm -rf "$state"' EXIT
# CPU time per event on fixed replays (the same start state for every build: 300 and 500 events
# per particle into the N = 1e4 and 1e5 runs, phi ~0.52 and ~0.61), three times each.
echo "case,n,T0,start_event,phi,events,cpu_s,us_per_event,events_per_cpu_s,peak_rss_kB" > "$replays"
for k in 1 2 3; do
  "$bin" replay 10000 1e4 3000000 2000000 "$state/n1e4" >> "$replays"
  "$bin" replay 100000 1e4 50000000 3000000 "$state/n1e5" >> "$replays"
done
echo "case,n,T0,epsilon,phi,events,collisions,passes,cpu_s,wall_s,events_per_cpu_s,bytes_per_particle,stop,max_overlap" > "$out"
run() { "$bin" "$@" >> "$out" || echo "failed: $*" >&2; tail -n 1 "$out"; }
# Time to jamming and events/s against N (monodisperse, periodic, T0 = 1e4, epsilon = 1e-4).
for n in 1000 10000; do run mono $n 1e4 1e-4; done
# Run time against error: the epsilon sweep at N = 3000.
for eps in 1e-3 1e-4 1e-5 1e-6 1e-7; do run mono 3000 1e4 $eps; done
# Bidisperse 6.5:1, 30 % fines by volume, 30 000 spheres (T0 = 1e-2: fines 10 times, coarse
# spheres 0.1 times faster than they grow, Eq. (5)).
run bi 30000 6.5 0.3 1e-2 1e-4
# The seed's Table I pack in a rigid cylinder (70 000 particles, size ratio 29.3), 20 minutes at
# most (it jams in under 3 CPU minutes); T0 = 1e-4 keeps the fines (Eq. (5): speed ~ a^-3/2) at
# ~40 times their growth rate.
run table1 1e-4 1e-3 1200
# N = 1e5 with a 25-minute cap (a loaded machine gives a process a fraction of a core).
run mono 100000 1e4 1e-4 1500
# N = 1e6 with a 45-minute cap (~700 M events to jam, 0.7 GB).
run mono 1000000 1e4 1e-4 2700
# The T0 dependence of the seed's Fig. 5 (N = 1000, epsilon = 1e-7 as in the seed's Fig. 6).
for t0 in 1 1e2 1e4 1e6; do run mono 1000 $t0 1e-7; done
