#!/bin/sh
# The whole comparison against Ceres in one go: the BAL problems
# (bench/run_comparison.sh) and the simulated aerial blocks with Ceres'
# iterative solver and the reliability cost (bench/run_aerial.sh). Each
# script writes its sections of bench/README.md; see them for their
# environment variables (RUNS, RUNS_LARGE, RELIABILITY_RUNS, ITERATIVE_RUNS,
# THREADS, BUILD). With RUNS=5 RUNS_LARGE=3 RELIABILITY_RUNS=5 it takes
# about 15 minutes on 2 cores; run it on an otherwise idle machine.
#
# Usage: bench/run_all.sh [BUILD_DIR]      (default build)
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
bench/run_comparison.sh "$build"
BUILD=$build bench/run_aerial.sh
