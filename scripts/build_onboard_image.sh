#!/usr/bin/env bash
# Builds the onboard image (the Dockerfile) with whatever this machine has:
#   - `docker build` where a Docker engine answers;
#   - else Debian's buildah, on a local base image: a Debian bookworm root file system made by mmdebstrap
#     with the same Python 3.11 as python:3.11-slim-bookworm (for machines that cannot reach Docker Hub).
#     Needs root and `apt-get install buildah mmdebstrap`.
#
# Usage: scripts/build_onboard_image.sh [TAG]       (TAG defaults to overfomo-companion)
# Environment: OVERFOMO_BASE_CACHE  where the base root file system is kept between runs
#                                   (default /var/cache/overfomo)
#              OVERFOMO_BUILDER     docker or buildah, to choose instead of detecting
set -euo pipefail
cd "$(dirname "$0")/.."

tag=${1:-overfomo-companion}
cache=${OVERFOMO_BASE_CACHE:-/var/cache/overfomo}
# What goes into the base, and how: a change to either makes a new root file system (and base image) instead of
# reusing the old one. No pip: the Dockerfile's install stage adds it where it needs it, and the runtime keeps
# none. The merged-/usr hook gives usr-is-merged, not usrmerge (which pulls in the whole of perl, 50 MB), and
# dpkg leaves out manuals, translations and documentation (copyright files excepted) in this and later installs.
base_packages=python3,python-is-python3,ca-certificates
base_options=(
    --variant=apt --include="$base_packages" --hook-dir=/usr/share/mmdebstrap/hooks/merged-usr
    --dpkgopt='path-exclude=/usr/share/man/*' --dpkgopt='path-exclude=/usr/share/info/*'
    --dpkgopt='path-exclude=/usr/share/locale/*' --dpkgopt='path-include=/usr/share/locale/locale.alias'
    --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-include=/usr/share/doc/*/copyright'
    # PEP 668's marker goes: pip installs into the image's system Python, as in python:3.11-slim.
    --customize-hook='rm -f "$1"/usr/lib/python3*/EXTERNALLY-MANAGED'
    --customize-hook='rm -rf "$1"/var/lib/apt/lists/* "$1"/var/cache/apt/*.bin'
)
base_recipe=$(echo "${base_options[*]}" | md5sum | cut -c1-8)
base_rootfs=$cache/bookworm-python3-$base_recipe.tar
base_tag=localhost/overfomo-base:bookworm-python3-$base_recipe

die() { echo "build_onboard_image: error: $*" >&2; exit 2; }

builder=${OVERFOMO_BUILDER:-}
if [[ -z $builder ]]; then
    if command -v docker >/dev/null && docker info >/dev/null 2>&1; then
        builder=docker
    elif command -v buildah >/dev/null; then
        builder=buildah
    else
        die "no Docker engine and no buildah: install Docker, or 'apt-get install buildah mmdebstrap' (Debian)"
    fi
fi

if [[ $builder == docker ]]; then
    exec docker build -t "$tag" .
fi
[[ $builder == buildah ]] || die "OVERFOMO_BUILDER must be docker or buildah, not '$builder'"

# The local base image, made once and then reused from the cached root file system.
if ! buildah inspect --type image "$base_tag" >/dev/null 2>&1; then
    if [[ ! -s $base_rootfs ]]; then
        command -v mmdebstrap >/dev/null || die "the base image needs mmdebstrap: apt-get install mmdebstrap"
        mkdir -p "$cache"
        echo "build_onboard_image: making the Debian bookworm base in $base_rootfs" >&2
        [[ -d /usr/share/mmdebstrap/hooks/merged-usr ]] || die "mmdebstrap has no merged-usr hook: install mmdebstrap >= 1.0"
        mmdebstrap "${base_options[@]}" bookworm "${base_rootfs%.tar}.part.tar" http://deb.debian.org/debian
        mv "${base_rootfs%.tar}.part.tar" "$base_rootfs"
    fi
    container=$(buildah from scratch)
    trap 'buildah rm "$container" >/dev/null 2>&1 || true' EXIT
    buildah add --quiet "$container" "$base_rootfs" / >/dev/null
    buildah config --env PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
        --cmd python3 "$container"
    buildah commit --quiet "$container" "$base_tag" >/dev/null
    buildah rm "$container" >/dev/null
    trap - EXIT
fi

# chroot isolation and the host's network: what works inside an unprivileged CI container, no daemon. The
# build's RUN steps trust the certificates this machine trusts (a proxy's own authority, where the registries
# are reached through one); the bundle is mounted, not copied, so the image keeps Debian's.
host_certificates=/etc/ssl/certs/ca-certificates.crt
trust=()
[[ -s $host_certificates ]] && trust=(--volume "$host_certificates:$host_certificates:ro")
buildah bud --isolation chroot --network host --layers "${trust[@]}" --build-arg BASE="$base_tag" -t "$tag" .
