# Shared by the whole-run benchmark scripts in bench/: tools, measuring, statistics.
# shellcheck shell=bash
# shellcheck disable=SC2034  # the variables set here are read by the scripts that source this file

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
  [ -x /usr/bin/time ] || apt_install time || die "cannot install /usr/bin/time (Debian package 'time')"
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/shrt-$bench_name.XXXXXX")
  if [ "${2:-}" = "--keep" ]; then note "keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT; fi
}

# apt_install PACKAGE: installs a Debian package as root or through sudo without a password
# (apt-get update first when the package lists do not have it); fails when neither is possible.
apt_install() {
  local as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    sudo -n true 2>/dev/null || return 1
    as_root=(sudo -n)
  fi
  note "installing the Debian package $1"
  "${as_root[@]}" apt-get install -y -q "$1" >&2 ||
    { "${as_root[@]}" apt-get update -q >&2 && "${as_root[@]}" apt-get install -y -q "$1" >&2; }
}

# npm_tool DIR PACKAGE BIN: $npm_bin, the path of BIN from the npm PACKAGE installed in
# ${XDG_CACHE_HOME:-~/.cache}/shrt-bench/DIR (installed there when missing), or fails with
# the reason in $npm_why.
npm_tool() {
  local prefix=${XDG_CACHE_HOME:-$HOME/.cache}/shrt-bench/$1
  npm_bin="" npm_why=""
  if ! command -v node >/dev/null 2>&1; then npm_why="Node.js is not installed"; return 1; fi
  if [ ! -x "$prefix/node_modules/.bin/$3" ]; then
    command -v npm >/dev/null 2>&1 || { npm_why="npm is not installed"; return 1; }
    note "installing $2 into $prefix"
    mkdir -p "$prefix"
    npm install --prefix "$prefix" --no-audit --no-fund --loglevel=error "$2" >"$tmp/npm.log" 2>&1 ||
      { npm_why="npm install $2 failed: $(tail -n 2 "$tmp/npm.log" | tr '\n' ' ')"; return 1; }
  fi
  npm_bin=$prefix/node_modules/.bin/$3
}
npm_version() { node -p "require('$1/package.json').version"; }  # npm_version PACKAGE_DIR

# find_gltf_transform: $gt (the CLI), $gt_modules (its node_modules), $gt_version, or $gt_why.
find_gltf_transform() {
  gt="" gt_modules="" gt_version="" gt_why=""
  if [ "${NO_GLTF_TRANSFORM:-0}" = 1 ]; then gt_why="NO_GLTF_TRANSFORM=1"; return; fi
  npm_tool gltf-transform @gltf-transform/cli gltf-transform || { gt_why=$npm_why; return; }
  gt=$npm_bin
  gt_modules=$(dirname "$(dirname "$gt")")
  gt_version=$(npm_version "$gt_modules/@gltf-transform/core")
}

# find_gltfpack: $gp (gltfpack from npm: its WebAssembly build, run by Node), $gp_version, or $gp_why.
find_gltfpack() {
  gp="" gp_version="" gp_why=""
  if [ "${NO_GLTFPACK:-0}" = 1 ]; then gp_why="NO_GLTFPACK=1"; return; fi
  npm_tool gltfpack gltfpack gltfpack || { gp_why=$npm_why; return; }
  gp=$npm_bin
  gp_version=$(npm_version "$(dirname "$(dirname "$gp")")/gltfpack")
}

# find_assimp: $ai (the assimp command line of Debian's assimp-utils, installed with apt when
# root or sudo allows), $ai_version, or $ai_why.
find_assimp() {
  ai="" ai_version="" ai_why=""
  if [ "${NO_ASSIMP:-0}" = 1 ]; then ai_why="NO_ASSIMP=1"; return; fi
  if ! command -v assimp >/dev/null 2>&1 && ! apt_install assimp-utils; then
    ai_why="assimp-utils is not installed (no root or sudo to install it, or apt-get failed)"
    return
  fi
  ai=$(command -v assimp) || { ai_why="no assimp on PATH after installing assimp-utils"; return; }
  ai_version=$("$ai" version 2>/dev/null | sed -n 's/^Version \([^ ]*\).*/\1/p')
}

# find_gltf_validator: $gv (the node_modules holding the npm package gltf-validator, by default
# tests/validator's, which .ci/test installs with npm ci), $gv_version, or $gv_why.
find_gltf_validator() {
  gv="" gv_version="" gv_why=""
  if [ "${NO_GLTF_VALIDATOR:-0}" = 1 ]; then gv_why="NO_GLTF_VALIDATOR=1"; return; fi
  local modules=${GLTF_VALIDATOR_MODULES:-$root/tests/validator/node_modules}
  if ! command -v node >/dev/null 2>&1; then gv_why="Node.js is not installed"; return; fi
  [ -f "$modules/gltf-validator/package.json" ] ||
    { gv_why="no $modules/gltf-validator (npm ci --prefix tests/validator installs it)"; return; }
  gv=$modules gv_version=$(npm_version "$modules/gltf-validator")
}

# measure LABEL CMD...: one run, stdout to /dev/null; appends "wall_s rss_kib" to $tmp/LABEL.
measure() { measure_try "$@" || { cat "$tmp/$1.err" >&2; die "failed: ${*:2}"; }; }
# measure_try LABEL CMD...: the same, but a failing CMD leaves its standard error in
# $tmp/LABEL.err, adds no line and returns 1.
measure_try() {
  local label=$1
  shift
  local t0 t1
  t0=$EPOCHREALTIME
  /usr/bin/time -f '%e %M' -o "$tmp/time.out" "$@" >/dev/null 2>"$tmp/$label.err" || return 1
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
