#!/usr/bin/env bash
# Installs libpvhpose for C and C++ users: a stripped libpvhpose.so with its soname and
# version links, libpvhpose.a, pvhpose.h and a pvhpose.pc whose paths are the prefix's.
# It does what `cargo cinstall -p pvhpose-capi --profile dist` (cargo-c) does, without cargo-c.
#
#   capi/install.sh [--prefix /usr/local] [--libdir DIR] [--includedir DIR]
#                   [--profile dist] [--no-bundled-models] [--no-tract] [--features "ort"]
#                   [--from TARGET_PROFILE_DIR]
#
# --no-tract leaves the tract backend out (native only: 37 MB with the models, 1.1 MB
# without; the default is 63 MB). --from takes libraries already built (e.g. target/debug
# after `cargo build --workspace`) instead of building; DESTDIR stages the install as
# make's does. Then:
#   cc app.c $(PKG_CONFIG_PATH=PREFIX/lib/pkgconfig pkg-config --cflags --libs pvhpose)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
prefix=/usr/local libdir= includedir= profile=dist from= features= bundled=1 tract=1
while [ $# -gt 0 ]; do
    case "$1" in
        --prefix) prefix=$2; shift 2 ;;
        --libdir) libdir=$2; shift 2 ;;
        --includedir) includedir=$2; shift 2 ;;
        --profile) profile=$2; shift 2 ;;
        --features) features=$2; shift 2 ;;
        --no-bundled-models) bundled=0; shift ;;
        --no-tract) tract=0; shift ;;
        --from) from=$2; shift 2 ;;
        -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
        *) echo "install.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
done
case "$prefix" in /*) ;; *) echo "install.sh: --prefix must be absolute, got '$prefix'" >&2; exit 2 ;; esac
libdir=${libdir:-$prefix/lib}
includedir=${includedir:-$prefix/include}

version=$(sed -n 's/^version = "\(.*\)"/\1/p' "$root/Cargo.toml" | head -1)
IFS=. read -r major minor patch <<<"$version"
soname="libpvhpose.so.$major.$minor"

if [ -z "$from" ]; then
    # The crate's default features are bundled-models and tract; each can be left out.
    [ "$bundled" = 1 ] && features="bundled-models $features"
    [ "$tract" = 1 ] && features="tract $features"
    args=(build -p pvhpose-capi --profile "$profile" --no-default-features --features "$features")
    (cd "$root" && cargo "${args[@]}")
    dir=$profile
    [ "$profile" = dev ] && dir=debug
    from="${CARGO_TARGET_DIR:-$root/target}/$dir"
fi
for f in libpvhpose.so libpvhpose.a; do
    [ -f "$from/$f" ] || { echo "install.sh: $from/$f not found (build it first, or drop --from)" >&2; exit 1; }
done
if command -v readelf >/dev/null && ! readelf -d "$from/libpvhpose.so" | grep -q "SONAME.*\[$soname\]"; then
    echo "install.sh: $from/libpvhpose.so has no soname $soname (capi/build.rs sets it)" >&2
    exit 1
fi

dest_lib="${DESTDIR:-}$libdir" dest_inc="${DESTDIR:-}$includedir"
mkdir -p "$dest_lib/pkgconfig" "$dest_inc"
install -m 0755 "$from/libpvhpose.so" "$dest_lib/libpvhpose.so.$version"
strip --strip-unneeded "$dest_lib/libpvhpose.so.$version"
ln -sfn "libpvhpose.so.$version" "$dest_lib/$soname"
ln -sfn "$soname" "$dest_lib/libpvhpose.so"
install -m 0644 "$from/libpvhpose.a" "$dest_lib/libpvhpose.a"
strip --strip-debug "$dest_lib/libpvhpose.a"
install -m 0644 "$root/include/pvhpose.h" "$dest_inc/pvhpose.h"
cat >"$dest_lib/pkgconfig/pvhpose.pc" <<PC
prefix=$prefix
libdir=$libdir
includedir=$includedir

Name: pvhpose
Description: 3D human pose and up-scaled body volume from calibrated multi-camera mattes
Version: $version
Cflags: -I\${includedir}
Libs: -L\${libdir} -lpvhpose
Libs.private: -lpthread -ldl -lm -lrt -Wl,-z,noexecstack
PC
echo "installed pvhpose $version into ${DESTDIR:-}$prefix:"
ls -l "$dest_lib"/libpvhpose* "$dest_inc/pvhpose.h" "$dest_lib/pkgconfig/pvhpose.pc" | sed 's/^/  /'
