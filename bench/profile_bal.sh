#!/usr/bin/env bash
# Where the time of `alidade bal` goes: runs it under valgrind's callgrind
# (instruction counts, unaffected by the machine's load) and prints the
# inclusive instructions of each phase of the adjustment and their share of
# the adjustment (setup plus solve). It runs with one thread
# (OMP_NUM_THREADS=1, pass --threads 1), so every phase is counted inside
# the adjustment's call tree; instruction shares do not depend on the thread count.
#
#   phase              function (inclusive)
#   setup              lsq::make_linearized_system (pattern, ordering, symbolic analysis)
#   assembly           NormalEquations::assemble (Jacobians, normal equations, Schur complement)
#   factorisation      CholmodSolver::factorize (or the dense solver's)
#   back-substitution  CholmodSolver::solve + NormalEquations::back_substitute
#   cost evaluation    lsq::weighted_square_sum (v^T P v at the trial states)
#   covariance         Adjustment::covariance (with --covariance only)
#
# Usage: bench/profile_bal.sh ALIDADE PROBLEM.txt.bz2 [alidade bal options...]
# Example: bench/profile_bal.sh build/cli/alidade ../shared/data/bal/problem-16-22106-pre.txt.bz2 --threads 1
set -euo pipefail
alidade=$1
problem=$2
shift 2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out" "$alidade" bal "$problem" "$@" > /dev/null 2>&1 || true
callgrind_annotate --inclusive=yes --threshold=100 "$out" 2> /dev/null | awk '
  function count(s) { gsub(",", "", s); return s + 0 }
  / \?\?\?:|:/ {
    ir = count($1)
    if ($0 ~ /alidade::lsq::Adjustment::solve\(\)/) { if (ir > solve) solve = ir }
    else if ($0 ~ /alidade::lsq::make_linearized_system\(/) setup += ir
    else if ($0 ~ /NormalEquations::assemble\(/) assembly += ir
    else if ($0 ~ /Solver::factorize\(/) factorisation += ir
    else if ($0 ~ /CholmodSolver::solve\(|DenseSolver::solve\(/) solve_reduced += ir
    else if ($0 ~ /NormalEquations::back_substitute\(/) back += ir
    else if ($0 ~ /weighted_square_sum\(.*_omp_fn/) cost += ir
    else if ($0 ~ /alidade::lsq::Adjustment::covariance\(\)/) { if (ir > covariance) covariance = ir }
  }
  END {
    if (solve == 0) { print "profile_bal: no Adjustment::solve in the profile" > "/dev/stderr"; exit 1 }
    total = setup + solve  # the constructor (setup) runs before solve()
    printf "%-18s %16s %8s\n", "phase", "instructions", "share"
    printf "%-18s %16.0f %7.1f%%\n", "adjustment", total, 100
    printf "%-18s %16.0f %7.1f%%\n", "setup", setup, 100 * setup / total
    printf "%-18s %16.0f %7.1f%%\n", "assembly", assembly, 100 * assembly / total
    printf "%-18s %16.0f %7.1f%%\n", "factorisation", factorisation, 100 * factorisation / total
    printf "%-18s %16.0f %7.1f%%\n", "back-substitution", solve_reduced + back,
      100 * (solve_reduced + back) / total
    printf "%-18s %16.0f %7.1f%%\n", "cost evaluation", cost, 100 * cost / total
    rest = solve - assembly - factorisation - solve_reduced - back - cost
    printf "%-18s %16.0f %7.1f%%\n", "other", rest, 100 * rest / total
    if (covariance > 0)
      printf "%-18s %16.0f %7.1f%% (after the adjustment)\n", "covariance", covariance, 100 * covariance / total
  }'
