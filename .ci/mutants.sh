#!/usr/bin/env bash
# Mutation testing with cargo-mutants (TESTING.md, "Mutation testing").
#
#   bash .ci/mutants.sh              the smoke shard: a fixed handful of mutants (.ci/mutants-smoke.txt), ~2-3 min;
#                                    fails if any is missed (or if a pattern no longer matches one mutant)
#   bash .ci/mutants.sh --full       the seeded, file-stratified sample of TESTING.md (300 mutants, seed 13)
#   bash .ci/mutants.sh --full GROUP ...   only these groups of the sample (names below)
#   bash .ci/mutants.sh --list       the sample, without running it
#   bash .ci/mutants.sh --names FILE GROUP   the mutants named in FILE (one a line, e.g. a sample drawn
#                                    at another commit and mapped by .ci/mutants_map.py), GROUP's tests;
#                                    results in target/mutants-out/GROUP-names
#   MUTANTS_SHARD=K/N bash .ci/mutants.sh --full GROUP ...   shard K (from 0) of N of each group
#                                    (cargo-mutants' --shard; results in target/mutants-out/GROUP-shardK)
#
# Each group of source files is tested only with the test targets that cover it (GROUP_TESTS), in
# the `mutants` profile of Cargo.toml, so a mutant costs seconds instead of the whole suite's 45 s.
# Results: target/mutants-out/GROUP/mutants.out/{caught,missed,timeout,unviable}.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
set -f # the globs below are cargo-mutants', not the shell's

CARGO_MUTANTS_VERSION=27.1.0
if ! cargo mutants --version 2>/dev/null | grep -q "$CARGO_MUTANTS_VERSION"; then
  cargo install cargo-mutants --locked --version "$CARGO_MUTANTS_VERSION"
fi

# cargo-mutants builds in a copy of the tree; one shared target directory keeps the
# dependencies warm across mutants and groups (only vzorek recompiles).
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$PWD/target}

SIZE=${MUTANTS_SAMPLE_SIZE:-300}
SEED=${MUTANTS_SEED:-13}
GROUPS_ALL=(table envmap warp phong qmc scramble sampler)

declare -A GROUP_FILES=(
  [table]="src/distribution/table.rs"
  [envmap]="src/distribution/envmap.rs"
  [warp]="src/warp/disk.rs src/warp/hemisphere.rs src/warp/sphere.rs src/warp/cone.rs src/warp/triangle.rs src/warp/phong_lobe.rs src/warp/mod.rs"
  [phong]="src/brdf/phong.rs"
  [qmc]="src/qmc/mod.rs src/qmc/radical_inverse.rs src/qmc/primes.rs src/qmc/points.rs"
  [scramble]="src/qmc/scramble.rs src/qmc/affine.rs"
  [sampler]="src/sampler/**"
)
declare -A GROUP_TESTS=(
  [table]="--lib --test distribution_discrete --test distribution_reachability --test distribution_continuous --test distribution_piecewise_linear --test properties_distribution"
  [envmap]="--test distribution_envmap --test properties_distribution --test regressions"
  [warp]="--lib --test warp_chi2 --test warp_round_trip --test warp_special_floats --test warp_pdf_integral --test warp_golden --test properties_warp"
  [phong]="--test brdf_chi2 --test brdf_edge_cases --test brdf_unbiased --test brdf_albedo --test properties_sampler_brdf"
  [qmc]="--lib --test qmc_radical_inverse --test qmc_fast_paths --test qmc_points --test properties_qmc"
  [scramble]="--lib --test qmc_scramble --test qmc_owen_nesting --test qmc_fast_paths --test properties_qmc --test sampler"
  [sampler]="--lib --test sampler --test properties_sampler_brdf --test convergence --test discrepancy --test qmc_fast_paths"
)

file_args() { # GROUP... -> -f FILE ...
  local g f
  for g in "$@"; do for f in ${GROUP_FILES[$g]}; do printf -- '-f\n%s\n' "$f"; done; done
}

# A regex matching exactly the given mutant names (one a line on stdin), for --re.
names_regex() {
  python3 -c '
import re, sys
meta = set("\\.+*?()|[]{}^$")
esc = lambda s: "".join("\\" + c if c in meta else c for c in s)
print("^(" + "|".join(esc(l.rstrip("\n")) for l in sys.stdin if l.strip()) + ")$")'
}

# run GROUP OUT_NAME REGEX EXPECTED: cargo mutants over GROUP's files and tests; prints the counts.
run_group() {
  local group=$1 out=target/mutants-out/$2 regex=$3
  mapfile -t files < <(file_args "$group")
  mkdir -p "$out"
  # No baseline run: the tests are the green ones of main; the timeout is fixed instead of
  # measured (a test run here takes 5-25 s on the shared 2-core VM).
  # The test selection goes to every cargo call (-C), so the build step builds only those
  # test targets too (arguments after `--` reach only `cargo test`'s run, not its build).
  local cargo_args=() a
  for a in ${GROUP_TESTS[$group]}; do cargo_args+=(-C "$a"); done
  # Build the dependencies first: on a cold target directory the first mutant's build would
  # spend its 300 s budget on them and be recorded as a (caught) timeout.
  # shellcheck disable=SC2086 # GROUP_TESTS holds several arguments
  nice cargo test --no-run -q --profile mutants -p vzorek --all-features ${GROUP_TESTS[$group]}
  local shard=()
  [[ -z ${MUTANTS_SHARD:-} || $group == smoke ]] || shard=(--shard "$MUTANTS_SHARD")
  nice cargo mutants --no-shuffle --baseline skip --timeout 120 --build-timeout 300 \
    "${files[@]}" --re "$regex" -o "$out" "${shard[@]}" "${cargo_args[@]}" || true
  local o=$out/mutants.out
  printf '%-9s caught %3d  missed %3d  timeout %3d  unviable %3d\n' "$group" \
    "$(wc -l < "$o/caught.txt")" "$(wc -l < "$o/missed.txt")" \
    "$(wc -l < "$o/timeout.txt")" "$(wc -l < "$o/unviable.txt")"
}

sample() { # the seeded sample over every group's files, one name a line
  mapfile -t files < <(file_args "${GROUPS_ALL[@]}")
  cargo mutants --list --json "${files[@]}" | python3 .ci/mutants_sample.py "$SIZE" "$SEED"
}

group_names() { # GROUP: the names of the sample (stdin) in GROUP's files
  local f pat=""
  for f in ${GROUP_FILES[$1]}; do pat+="${pat:+|}^${f//\*\*/[^:]*}:"; done
  grep -E "$pat" || true
}

case "${1:-}" in
  --list)
    sample
    ;;
  --full)
    shift
    groups=("$@")
    ((${#groups[@]})) || groups=("${GROUPS_ALL[@]}")
    mkdir -p target/mutants-out
    sample > target/mutants-out/sample.txt
    echo "sample: $(wc -l < target/mutants-out/sample.txt) mutants (seed $SEED), target/mutants-out/sample.txt"
    for g in "${groups[@]}"; do
      names=$(group_names "$g" < target/mutants-out/sample.txt)
      [[ -n $names ]] || continue
      run_group "$g" "$g${MUTANTS_SHARD:+-shard${MUTANTS_SHARD%/*}}" "$(names_regex <<< "$names")"
    done
    ;;
  --names)
    [[ $# == 3 && -n ${GROUP_FILES[$3]:-} ]] || { echo "usage: $0 --names FILE GROUP" >&2; exit 2; }
    names=$(group_names "$3" < "$2")
    [[ -n $names ]] || { echo "no mutant of group $3 in $2" >&2; exit 1; }
    run_group "$3" "$3-names" "$(names_regex <<< "$names")"
    ;;
  "")
    # The smoke shard: one cargo-mutants run over the mutants of .ci/mutants-smoke.txt (one
    # "GROUP<TAB>FILE<TAB>regex" a line; function and replacement, no line numbers, so the shard
    # survives edits elsewhere in a file), with the union of their groups' tests. Fails if a
    # regex does not match exactly one mutant or if any mutant is not caught.
    mapfile -t smoke < <(grep -v '^#' .ci/mutants-smoke.txt | grep .)
    smoke_groups=() smoke_files=() regexes=()
    for line in "${smoke[@]}"; do
      IFS=$'\t' read -r g file regex <<< "$line"
      # (cargo-mutants 27.1 lists "delete field" mutants whatever --re says: hence one file
      # per line, and none of those files has such mutants.)
      n=$(cargo mutants --list -f "$file" --re "$regex" | wc -l)
      if [[ $n != 1 ]]; then
        echo "mutants smoke: '$regex' matches $n mutants in group $g, not 1: update .ci/mutants-smoke.txt" >&2
        exit 1
      fi
      smoke_groups+=("$g") smoke_files+=("$file") regexes+=("$regex")
    done
    GROUP_FILES[smoke]="${smoke_files[*]}"
    GROUP_TESTS[smoke]="--lib $(for g in "${smoke_groups[@]}"; do
      grep -oE -- '--test [a-z0-9_]+' <<< "${GROUP_TESTS[$g]}"; done | sort -u | tr '\n' ' ')"
    union=$(IFS='|'; echo "${regexes[*]}")
    rm -rf target/mutants-out/smoke
    run_group smoke smoke "$union"
    o=target/mutants-out/smoke/mutants.out
    caught=$(cat "$o/caught.txt" "$o/timeout.txt" | wc -l)
    if [[ $caught != "${#smoke[@]}" ]]; then
      echo "mutants smoke: $caught of ${#smoke[@]} caught; not caught:" >&2
      cat "$o/missed.txt" "$o/unviable.txt" >&2
      exit 1
    fi
    echo "mutants smoke: all ${#smoke[@]} caught"
    ;;
  *)
    echo "usage: $0 [--full [GROUP...] | --list]" >&2
    exit 2
    ;;
esac
