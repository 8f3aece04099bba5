# Shared by the whole-run benchmark scripts in bench/: tools, measuring, statistics.
# shellcheck shell=bash

die() { echo "$bench_name: $*" >&2; exit 1; }
note() { echo "$bench_name: $*" >&2; }

# bench_setup NAME [--keep]: $shrt and $gen (built when missing), /usr/bin/time, $tmp.
bench_setup() {
  bench_name=$1
  local build=${SHRT_BUILD_DIR:-$root/build/release}
  shrt=$build/shrt gen=$build/make_big_scene
  if [ ! -x "$shrt" ] || [ ! -x "$gen" ]; then
    note "building $build (shrt or make_big_scene missing)"
    (cd "$root" && { [ -f "$build/build.ninja" ] || cmake --preset release >/dev/null; } &&
      cmake --build "$build" >&2) || die "build failed"
  fi
  if [ ! -x /usr/bin/time ]; then
    local as_root=()
    [ "$(id -u)" -ne 0 ] && as_root=(sudo)
    "${as_root[@]}" apt-get install -y -q time >&2 || die "cannot install /usr/bin/time"
  fi
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/shrt-$bench_name.XXXXXX")
  if [ "${2:-}" = "--keep" ]; then note "keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT; fi
}

# find_gltf_transform: $gt (the CLI), $gt_modules (its node_modules), $gt_version, or $gt_why.
find_gltf_transform() {
  gt="" gt_modules="" gt_version="" gt_why=""
  if [ "${NO_GLTF_TRANSFORM:-0}" = 1 ]; then gt_why="NO_GLTF_TRANSFORM=1"; return; fi
  local prefix=${XDG_CACHE_HOME:-$HOME/.cache}/shrt-bench/gltf-transform
  if ! command -v node >/dev/null 2>&1; then gt_why="Node.js is not installed"; return; fi
  if [ ! -x "$prefix/node_modules/.bin/gltf-transform" ]; then
    command -v npm >/dev/null 2>&1 || { gt_why="npm is not installed"; return; }
    note "installing @gltf-transform/cli into $prefix"
    mkdir -p "$prefix"
    npm install --prefix "$prefix" --no-audit --no-fund --loglevel=error @gltf-transform/cli >"$tmp/npm.log" 2>&1 ||
      { gt_why="npm install @gltf-transform/cli failed"; return; }
  fi
  gt=$prefix/node_modules/.bin/gltf-transform gt_modules=$prefix/node_modules
  gt_version=$(node -p "require('$gt_modules/@gltf-transform/core/package.json').version")
}

# measure LABEL CMD...: one run, stdout to /dev/null; appends "wall_s rss_kib" to $tmp/LABEL.
measure() {
  local label=$1
  shift
  local t0 t1
  t0=$EPOCHREALTIME
  /usr/bin/time -f '%e %M' -o "$tmp/time.out" "$@" >/dev/null 2>"$tmp/stderr.out" ||
    { cat "$tmp/stderr.out" >&2; die "failed: $*"; }
  t1=$EPOCHREALTIME
  echo "$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.6f", b - a}') $(tail -n 1 "$tmp/time.out" | awk '{print $2}')" \
    >>"$tmp/$label"
}
median() {  # median of column $2 of file $1
  awk -v c="$2" '{print $c}' "$1" | sort -g |
    awk '{v[NR]=$1} END{if (NR % 2) print v[(NR+1)/2]; else printf "%.6f\n", (v[NR/2]+v[NR/2+1])/2}'
}
spread() {  # "min-max" of column $2 of file $1 in printf format $3
  awk -v c="$2" -v f="$3" 'NR==1{lo=hi=$c} {if($c<lo)lo=$c; if($c>hi)hi=$c} END{printf f "-" f, lo, hi}' "$1"
}
div() { awk -v a="$1" -v b="$2" 'BEGIN{if (b == 0) print "-"; else printf "%.2f", a / b}'; }
mib() { awk -v k="$1" 'BEGIN{printf "%.1f", k / 1024}'; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
bench_commit() {
  local c
  c=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo "?")
  [ -n "$(git -C "$root" status --porcelain -- src 2>/dev/null)" ] && c+=" (src/ modified)"
  echo "$c"
}
