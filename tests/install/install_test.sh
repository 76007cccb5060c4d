#!/usr/bin/env bash
# install_test.sh prefix BUILD_DIR: `cmake --install BUILD_DIR --prefix TMP`, then the installed
#   shadestep exports lesson 01 by name from a folder with no lessons in it (so it found them under
#   TMP/share/shadestep/lessons), and with those lessons moved away it fails naming that folder
#   (so it never falls back to the source tree).
# install_test.sh deb BUILD_DIR: `cpack -G DEB` in BUILD_DIR, the .deb's fields and files, then
#   `dpkg-deb -x` into TMP and the unpacked usr/bin/shadestep --help.
set -euo pipefail
mode=$1
build=$(cd "$2" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shadestep-install-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

case "$mode" in
  prefix)
    cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
    for f in bin/shadestep bin/shadestep-view share/shadestep/lessons/01-illumination.json \
             share/shadestep/lessons/scenes/deck-triangle.json share/applications/shadestep.desktop \
             share/icons/hicolor/256x256/apps/shadestep.png share/icons/hicolor/scalable/apps/shadestep.svg; do
      [ -e "$tmp/prefix/$f" ] || fail "not installed: $f"
    done
    mkdir "$tmp/work"
    cd "$tmp/work"
    "$tmp/prefix/bin/shadestep" export 01-illumination.json --out "$tmp/work/figures" --no-deck-figures \
      >"$tmp/export.log" 2>&1 || { cat "$tmp/export.log" >&2; fail "installed shadestep export 01-illumination.json"; }
    [ -s "$tmp/work/figures/index.html" ] || fail "no index.html"
    ls "$tmp/work/figures"/01-illumination/step-*-stage.png >/dev/null || fail "no stage figures for lesson 01"
    grep -q "OpenGL reference: Mesa llvmpipe through\|Referência OpenGL: Mesa llvmpipe via" "$tmp/work/figures/index.html" \
      || fail "index.html does not name the OpenGL backend"
    echo "installed export: $(ls "$tmp/work/figures/01-illumination" | wc -l) files for lesson 01"
    mv "$tmp/prefix/share/shadestep/lessons" "$tmp/lessons-moved"
    set +e
    "$tmp/prefix/bin/shadestep" export 01-illumination.json --out "$tmp/work/again" --no-deck-figures >"$tmp/again.log" 2>&1
    code=$?
    set -e
    [ "$code" = 2 ] || { cat "$tmp/again.log" >&2; fail "without its lessons the installed shadestep exited $code, not 2"; }
    grep -q "$tmp/prefix/bin/../share/shadestep/lessons/01-illumination.json" "$tmp/again.log" \
      || { cat "$tmp/again.log" >&2; fail "the error does not name the install prefix's lessons"; }
    echo "without its lessons: exit 2, $(head -n1 "$tmp/again.log")"
    ;;
  deb)
    (cd "$build" && cpack -G DEB -B "$tmp/cpack" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB"; }
    deb=$(ls "$tmp"/cpack/shadestep_*.deb)
    depends=$(dpkg-deb -f "$deb" Depends)
    echo "$(basename "$deb"): Depends: $depends"
    # From dpkg-shlibdeps (the linked libraries) and packaging/CMakeLists.txt (loaded by name).
    expected="libglfw3 libgl1 libstdc++6 fonts-dejavu-core libgl1-mesa-dri"
    [ -e "$build/app/gl/libshadestep_gl_osmesa.a" ] && expected="$expected libosmesa6"
    [ -e "$build/app/gl/libshadestep_gl_egl.a" ] && expected="$expected libegl1 libopengl0 libegl-mesa0"
    names=$(echo "$depends" | tr ',|' '\n\n' | sed 's/^ *//; s/ .*//')  # package names, versions dropped
    for d in $expected; do
      echo "$names" | grep -qxF "$d" || fail "Depends lacks $d"
    done
    contents=$(dpkg-deb -c "$deb")
    for f in ./usr/bin/shadestep ./usr/bin/shadestep-view ./usr/share/shadestep/lessons/01-illumination.json \
             ./usr/share/applications/shadestep.desktop ./usr/share/icons/hicolor/256x256/apps/shadestep.png; do
      echo "$contents" | grep -q " $f\$" || fail "the .deb lacks $f"
    done
    dpkg-deb -x "$deb" "$tmp/root"
    "$tmp/root/usr/bin/shadestep" --help >"$tmp/help.txt" || fail "the unpacked shadestep --help"
    grep -q "shadestep: how a polygon's pixels get their colour" "$tmp/help.txt" || fail "unexpected --help text"
    echo "unpacked usr/bin/shadestep --help: $(wc -l <"$tmp/help.txt") lines"
    ;;
  *) fail "usage: install_test.sh prefix|deb BUILD_DIR" ;;
esac
