# The spotkick image for cluster runs (docs/container.md): two stages from the same Debian 12
# base. `build` runs the project's own scripts/setup.sh (its Debian packages, then the release
# preset into build/release) and installs into /opt/spotkick; `runtime` holds only the program,
# its video plugin, the assets and the Debian packages of the shared libraries they link (plus
# Mesa's llvmpipe for headless EGL), runs as a non-root user in /work, ENTRYPOINT spotkick.
#
# Build it with scripts/image.sh build (a clean clone of HEAD; --pull=never on the local
# debian:12 that scripts/image.sh base makes where no registry is reachable), or by hand:
#   podman build --pull=never -t spotkick:latest -f Containerfile .
ARG BASE=debian:12

FROM ${BASE} AS build
ARG SPOTKICK_JOBS=
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# setup.sh's package list first, in a layer of its own: a rebuild after a source change starts
# from the installed toolchain (setup.sh itself then finds nothing missing and goes on to build).
COPY scripts/setup.sh scripts/setup.sh
RUN bash -c 'set -euo pipefail; \
      eval "$(sed -n "/^SPOTKICK_PACKAGES=(/,/^)/p" scripts/setup.sh)"; \
      apt-get update -qq; \
      apt-get install -y -qq --no-install-recommends "${SPOTKICK_PACKAGES[@]}" >/dev/null; \
      rm -rf /var/lib/apt/lists/*'
COPY . /src
# setup.sh builds `cmake --preset ${SPOTKICK_PRESET:-release}`, and a preset cannot take -D
# flags there. So a user preset `container` that inherits `release` (same generator, Release,
# binaryDir build/release) with the GoogleTest suite, the benchmarks and the Python module off
# (the image ships only the program: a shorter build), no ccache (an empty cache in a fresh
# layer only costs) and the install prefix /opt/spotkick (compiled in as the assets' fallback
# place). setup.sh, unchanged, then installs what is missing and builds it.
RUN printf '%s\n' '{"version": 6, "configurePresets": [{"name": "container", "inherits": "release",' \
      ' "cacheVariables": {"SPOTKICK_BUILD_TESTS": "OFF", "SPOTKICK_BUILD_BENCH": "OFF",' \
      ' "SPOTKICK_PYTHON": "OFF", "SPOTKICK_CCACHE": "OFF", "CMAKE_INSTALL_PREFIX": "/opt/spotkick"}}],' \
      ' "buildPresets": [{"name": "container", "configurePreset": "container"}]}' >CMakeUserPresets.json \
 && SPOTKICK_PRESET=container SPOTKICK_JOBS="${SPOTKICK_JOBS:-$(nproc)}" ./scripts/setup.sh \
 && cmake --install build/release --prefix /opt/spotkick >/dev/null
# The Debian packages that hold the shared libraries the program and its plugin link (ldd, then
# dpkg -S; merged /usr: a library may be registered under /lib or /usr/lib), for the runtime stage.
RUN bash -c 'set -euo pipefail; \
      libs=$(for f in /opt/spotkick/bin/spotkick /opt/spotkick/lib/spotkick/*.so; do ldd "$f"; done); \
      if grep "not found" <<<"$libs"; then exit 1; fi; \
      awk "/=> \\//{print \$3}" <<<"$libs" | sort -u | while read -r lib; do \
        real=$(readlink -f "$lib"); \
        for p in "$lib" "${lib#/usr}" "/usr$lib" "$real" "${real#/usr}" "/usr$real"; do \
          if pkg=$(dpkg -S "$p" 2>/dev/null); then echo "${pkg%%:*}"; continue 2; fi; \
        done; \
        echo "no Debian package holds $lib" >&2; exit 1; \
      done | sort -u >/opt/spotkick/share/spotkick/runtime-packages.txt; \
      echo "runtime packages: $(wc -l </opt/spotkick/share/spotkick/runtime-packages.txt)"'

FROM ${BASE} AS runtime
ARG REVISION=unknown
LABEL org.opencontainers.image.title="spotkick" \
      org.opencontainers.image.description="Penalty-kick robot simulator: headless episodes, batches, matches" \
      org.opencontainers.image.revision="${REVISION}"
# The runtime packages (layer kept while the list is unchanged), plus what is loaded at run time
# and so invisible to ldd: Mesa's EGL vendor library (found through libglvnd) and its llvmpipe
# driver, for rendering the head camera without a display or a GPU.
COPY --from=build /opt/spotkick/share/spotkick/runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      $(cat /tmp/runtime-packages.txt) libegl-mesa0 libgl1-mesa-dri >/dev/null \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt \
 && useradd --uid 1000 --user-group --create-home --shell /bin/bash spotkick \
 && mkdir /work && chown 1000:1000 /work
# The program, its plugin (found next to it, ../lib/spotkick) and the assets; not the headers,
# static libraries and CMake package files that the install also writes.
COPY --from=build /opt/spotkick/bin /opt/spotkick/bin
COPY --from=build /opt/spotkick/lib/spotkick /opt/spotkick/lib/spotkick
COPY --from=build /opt/spotkick/share/spotkick /opt/spotkick/share/spotkick
ENV PATH=/opt/spotkick/bin:$PATH \
    SPOTKICK_ASSETS=/opt/spotkick/share/spotkick/assets
# Numeric, so that Kubernetes' runAsNonRoot can check it.
USER 1000:1000
WORKDIR /work
ENTRYPOINT ["spotkick"]
CMD ["--help"]
