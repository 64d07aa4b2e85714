#!/usr/bin/env bash
# The build's libraries (src/build.mk): every pkg-config name of PKGS is found, HDF5 is the serial
# library (hdf5-serial, whatever Debian's hdf5.pc alternative points to), each name's Debian package
# in PKG_DEBIAN is the one that installs its .pc file here and is listed in env/packages.txt; and a
# name that pkg-config cannot find stops the build before anything is compiled, with pkg-config's own
# message and the Debian package to install (fixtures: a made-up name, and the real names with
# pkg-config's search path emptied). Last line: "build: N passed, M failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
t=$(mktemp -d "${TMPDIR:-/tmp}/sd_build.XXXXXX")
trap 'rm -rf "$t"' EXIT
np=0; nf=0
# check WORDS STATUS [WHY]: STATUS the exit status of the test, taken into a variable first (a
# command substitution in WORDS would reset $?)
check() { if [ "$2" = 0 ]; then np=$((np + 1)); echo "build: ok   $1"; else nf=$((nf + 1)); echo "build: FAIL $1${3:+: $3}"; fi; }
var() { make -s --no-print-directory --eval='sd-print-%: ; @echo $($*)' "sd-print-$1"; }
pkgs=$(var PKGS); deb=$(var PKG_DEBIAN)
make -s --no-print-directory pkgs-found > "$t/ok.log" 2>&1
st=$?; check "every pkg-config name of PKGS is found ($pkgs)" $st "$(tail -n 3 "$t/ok.log" | tr '\n' ' ')"
grep -qw hdf5-serial <<< "$pkgs"; st=$?; check "PKGS names hdf5-serial" $st
inc=$(pkg-config --cflags-only-I hdf5-serial 2>/dev/null | awk '{sub(/^-I/, "", $1); print $1}')
[ -f "$inc/H5pubconf.h" ] && ! grep -q '^#define H5_HAVE_PARALLEL' "$inc/H5pubconf.h"
st=$?; check "hdf5-serial is the serial library ($inc/H5pubconf.h defines no H5_HAVE_PARALLEL)" $st
for p in $pkgs; do
  d=$(tr ' ' '\n' <<< "$deb" | awk -F: -v p="$p" '$1 == p {print $2}')
  own=$(dpkg -S "$(pkg-config --variable=pcfiledir "$p" 2>/dev/null)/$p.pc" 2>/dev/null | cut -d: -f1)
  listed=$(sed 's/#.*//' env/packages.txt | grep -cxF "$d")
  [ -n "$d" ] && [ "$own" = "$d" ] && [ "$listed" -ge 1 ]
  st=$?; check "$p: Debian package '$d' installs $p.pc and env/packages.txt lists it" $st "dpkg -S says '$own', listed $listed times"
done
# a made-up name: make stops, pkg-config says it is not found, the build's line names it
make --no-print-directory bin/snapdisk PKGS="gsl sd-no-such-lib" > "$t/bad.log" 2>&1
rc=$?
[ $rc -ne 0 ] && grep -q "Package sd-no-such-lib was not found in the pkg-config search path" "$t/bad.log" &&
  grep -q "^build: pkg-config finds no sd-no-such-lib$" "$t/bad.log" && ! grep -q -- ' -c src/' "$t/bad.log"
st=$?; check "a missing name stops the build with pkg-config's message, before compiling" $st "exit $rc: $(head -c 400 "$t/bad.log" | tr '\n' ' ')"
# every real name missing (an empty search path): each line names its Debian package
mkdir -p "$t/pc"
env -u PKG_CONFIG_PATH PKG_CONFIG_LIBDIR="$t/pc" make -s --no-print-directory pkgs-found > "$t/none.log" 2>&1
rc=$?
n=$(grep -c "^build: pkg-config finds no [^ ]*: install the Debian package [^ ]* (env/packages.txt; make setup)$" "$t/none.log")
[ $rc -ne 0 ] && [ "$n" -eq "$(wc -w <<< "$pkgs")" ] && grep -q "libhdf5-dev" "$t/none.log"
st=$?; check "with no .pc file found, one line per name naming its Debian package ($n of $(wc -w <<< "$pkgs"))" $st "exit $rc: $(head -c 400 "$t/none.log" | tr '\n' ' ')"
echo "build: $np passed, $nf failed"
[ "$nf" -eq 0 ]
