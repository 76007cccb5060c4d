#!/usr/bin/env bash
# install_test.sh prefix BUILD_DIR: `cmake --install BUILD_DIR --prefix TMP`, then the installed
#   shadestep exports lesson 01 by name from a folder with no lessons in it (so it found them under
#   TMP/share/shadestep/lessons), and with those lessons moved away it fails naming that folder
#   (so it never falls back to the source tree).
# install_test.sh deb BUILD_DIR: `cpack -G DEB` in BUILD_DIR, the .deb's fields, files and size (at
#   most 8 MiB: stripped programs), then `dpkg -i` into TMP against a package database without any
#   -dev package, and the installed shadestep --help, shadestep-view --help and an export.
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
    size=$(stat -c %s "$deb")
    [ "$size" -le $((8 * 1024 * 1024)) ] || fail "the .deb is $size bytes, more than 8 MiB"
    echo "$(basename "$deb"): $size bytes"
    # dpkg -i into a root of its own, against this machine's package database with every -dev
    # package taken out: dpkg itself checks that Depends needs none of them.
    mkdir -p "$tmp/root" "$tmp/admin/info" "$tmp/admin/updates"
    touch "$tmp/admin/available"
    awk -v RS= -v ORS='\n\n' '!/(^|\n)Package: [^\n]*-dev(\n|$)/' /var/lib/dpkg/status >"$tmp/admin/status"
    grep -q '^Package: .*-dev$' "$tmp/admin/status" && fail "the private package database still lists -dev packages"
    for p in $(sed -n 's/^Package: //p' "$tmp/admin/status"); do : >"$tmp/admin/info/$p.list"; done
    dpkg --root="$tmp/root" --instdir="$tmp/root" --admindir="$tmp/admin" --force-not-root \
         --force-script-chrootless -i "$deb" >"$tmp/dpkg.log" 2>&1 || { cat "$tmp/dpkg.log" >&2; fail "dpkg -i"; }
    for prog in "$tmp"/root/usr/bin/*; do
      readelf -S "$prog" | grep -q '\.debug_info' && fail "$(basename "$prog") ships its debug info"
      # every shared library it loads comes from a package that is not a -dev package
      for lib in $(ldd "$prog" | sed -n 's/.*=> \(\/[^ ]*\) .*/\1/p'); do
        owner=$(dpkg -S "$(readlink -f "$lib")" 2>/dev/null | head -n1 | cut -d: -f1) || true
        case "$owner" in *-dev) fail "$(basename "$prog") loads $lib from $owner" ;; esac
      done
    done
    "$tmp/root/usr/bin/shadestep" --help >"$tmp/help.txt" || fail "the installed shadestep --help"
    grep -q "shadestep: how a polygon's pixels get their colour" "$tmp/help.txt" || fail "unexpected --help text"
    "$tmp/root/usr/bin/shadestep-view" --help >"$tmp/view-help.txt" || fail "the installed shadestep-view --help"
    grep -q -- "--clicker" "$tmp/view-help.txt" || fail "unexpected shadestep-view --help text"
    mkdir "$tmp/work" && cd "$tmp/work"
    "$tmp/root/usr/bin/shadestep" export 01-illumination.json --out "$tmp/work/figures" --no-deck-figures \
      >"$tmp/export.log" 2>&1 || { cat "$tmp/export.log" >&2; fail "the installed shadestep export 01-illumination.json"; }
    ls "$tmp/work/figures"/01-illumination/step-*-stage.png >/dev/null || fail "no stage figures for lesson 01"
    echo "dpkg -i without -dev packages: shadestep --help, shadestep-view --help, export of lesson 01 ($(ls "$tmp/work/figures/01-illumination" | wc -l) files)"
    ;;
  *) fail "usage: install_test.sh prefix|deb BUILD_DIR" ;;
esac
