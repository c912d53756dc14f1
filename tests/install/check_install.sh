#!/usr/bin/env bash
# The install works for a user: installs the build into a temporary prefix
# (`cmake --install BUILD --prefix X`), checks the layout (tools, static libraries, headers,
# man pages, CMake package, pkg-config file), then configures, builds and runs
# tests/install/consumer against X twice, through find_package(cgc) and through pkg-config,
# and checks the GLSL it prints.
#
# usage: check_install.sh BUILD_DIR SCRATCH_DIR [skip-reason]
# A third argument skips the test (exit 77, ctest's SKIP_RETURN_CODE): the sanitizer / fuzz
# builds install libraries instrumented for ASan / libFuzzer, which a plain consumer cannot link.
set -u
if [ $# -lt 2 ]; then
    echo "usage: $0 BUILD_DIR SCRATCH_DIR [skip-reason]" >&2
    exit 2
fi
if [ $# -ge 3 ] && [ -n "$3" ]; then
    echo "skipped: $3"
    exit 77
fi
BUILD=$(cd "$1" && pwd) || exit 2
SCRATCH=$2
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH" || exit 2
SCRATCH=$(cd "$SCRATCH" && pwd)
PREFIX=$SCRATCH/prefix
failures=0
fail() { echo "not ok - $*"; failures=$((failures + 1)); }
ok() { echo "ok - $*"; }

if timeout 300 cmake --install "$BUILD" --prefix "$PREFIX" >"$SCRATCH/install.log" 2>&1; then
    ok "cmake --install into $PREFIX"
else
    fail "cmake --install"; sed 's/^/#   /' "$SCRATCH/install.log"; exit 1
fi

# The layout. cgrender and cgimgdiff exist only where their dependencies were found.
libdir=$(cd "$PREFIX" && ls -d lib*/pkgconfig 2>/dev/null | head -n 1)
libdir=${libdir%/pkgconfig}
expected=(bin/cgc include/cgc/compiler.h include/cgc/diagnostics.h include/cgc/reflection_output.h
          include/cgc/version.h "$libdir/libcgc.a" "$libdir/libcgc_base.a"
          "$libdir/cmake/cgc/cgcConfig.cmake" "$libdir/cmake/cgc/cgcConfigVersion.cmake"
          "$libdir/cmake/cgc/cgcTargets.cmake" "$libdir/pkgconfig/cgc.pc"
          share/man/man1/cgc.1 share/man/man1/cgrender.1 share/man/man1/cgc-port.1
          bin/cgc-port bin/cgc-prime share/man/man1/cgc-prime.1 share/doc/cgc/LICENSE)
[ -x "$BUILD/cgrender" ] && expected+=(bin/cgrender bin/cgimgdiff)
for f in "${expected[@]}"; do
    if [ -e "$PREFIX/$f" ]; then ok "installed $f"; else fail "missing $PREFIX/$f"; fi
done
# No file of the build tree is needed any more: the package must not point back into it.
if grep -rqs "$BUILD" "$PREFIX/$libdir/cmake/cgc" "$PREFIX/$libdir/pkgconfig/cgc.pc"; then
    fail "the installed package refers to the build tree $BUILD"
else
    ok "the installed package does not refer to the build tree"
fi
# Every tool prints the one version of project(VERSION) (cgc/version.h).
want_version=$(sed -n 's/^#define CGC_VERSION "\(.*\)"$/\1/p' "$PREFIX/include/cgc/version.h")
tools=(cgc cgc-port cgc-prime)
[ -x "$PREFIX/bin/cgrender" ] && tools+=(cgrender cgimgdiff)
for tool in "${tools[@]}"; do
    version=$("$PREFIX/bin/$tool" --version 2>&1)
    if [ -n "$want_version" ] && grep -qF "$tool $want_version" <<<"$version"; then
        ok "installed $tool --version: $tool $want_version"
    else
        fail "installed $tool --version printed '$version', expected '$tool $want_version'"
    fi
done

# check_output NAME FILE: the consumer's GLSL is what cgc writes for its program.
check_output() {
    local name=$1 out=$2 missing=0 want
    for want in "// built against cgc " "#version 450" "layout(binding = 2) uniform sampler2D decal;" \
                "texture(decal, uv) * 0.5"; do
        grep -qF "$want" "$out" || { fail "$name: output lacks '$want'"; missing=1; }
    done
    [ $missing -eq 0 ] && ok "$name: the consumer prints the expected GLSL"
    if command -v glslangValidator >/dev/null; then
        grep -v "^// built against" "$out" >"$out.frag"
        if timeout 20 glslangValidator "$out.frag" >"$out.glslang" 2>&1; then
            ok "$name: glslangValidator accepts the consumer's GLSL"
        else
            fail "$name: glslangValidator rejects the consumer's GLSL"; sed 's/^/#   /' "$out.glslang"
        fi
    fi
}

# consumer NAME CMAKE_ARGS...: configure, build and run tests/install/consumer.
consumer() {
    local name=$1 dir=$SCRATCH/consumer-$1
    shift
    if ! timeout 300 cmake -S "$HERE/consumer" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" \
            >"$dir.configure.log" 2>&1; then
        fail "$name: configure"; sed 's/^/#   /' "$dir.configure.log"; return
    fi
    if ! timeout 600 cmake --build "$dir" >"$dir.build.log" 2>&1; then
        fail "$name: build"; sed 's/^/#   /' "$dir.build.log"; return
    fi
    ok "$name: configured and built"
    if timeout 60 "$dir/cgc_consumer" >"$dir.out" 2>"$dir.err"; then
        check_output "$name" "$dir.out"
    else
        fail "$name: the consumer failed"; sed 's/^/#   /' "$dir.err"
    fi
}

# Only the prefix is given: nothing may come from the build tree or from /usr/local.
consumer find_package -DCMAKE_PREFIX_PATH="$PREFIX"
PKG_CONFIG_PATH="$PREFIX/$libdir/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}" \
    consumer pkg-config -DCGC_CONSUMER_USE_PKGCONFIG=ON

echo "$failures failed"
[ $failures -eq 0 ]
