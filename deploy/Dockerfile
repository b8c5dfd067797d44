# The isee image: evosun, hinton, yars and isee with their data, on Debian 12. Build it from the
# repository root (docker-compose.yml and k8s/ use this name):
#   docker build -f deploy/Dockerfile -t isee:latest .
# Ports: 5600 evosun's farm endpoint (workers), 5601 evosun's operator endpoint (isee status/ctl),
# 5555 yars serve (isee.sim, meant for the worker's own hinton only).

# --- build: the -dev packages of scripts/install-deps and a Release build of the four programs ---
FROM debian:12 AS build
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/install-deps /src/scripts/install-deps
# ISEE_DEPS_BUILD_ONLY: no deployment test tools (docker-compose) in the image build.
RUN ISEE_DEPS_BUILD_ONLY=1 /src/scripts/install-deps && rm -rf /var/lib/apt/lists/*
# Only the source directories (never a developer's build-*/ or runs/); tests/ and bench/ are
# configured (not built) by the top-level CMakeLists.txt.
COPY CMakeLists.txt /src/
COPY common /src/common
COPY proto /src/proto
COPY hinton /src/hinton
COPY yars /src/yars
COPY evosun /src/evosun
COPY isee /src/isee
COPY experiments /src/experiments
COPY examples /src/examples
COPY tests /src/tests
COPY bench /src/bench
COPY fuzz /src/fuzz
COPY conformance /src/conformance
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DISEE_DATA_DIR=/usr/share/isee \
 && cmake --build /build -j"$(nproc)" --target evosun hinton yars isee
COPY deploy/runtime-packages /src/deploy/runtime-packages
RUN /src/deploy/runtime-packages /build/bin/evosun /build/bin/hinton /build/bin/yars /build/bin/isee \
      > /build/runtime-packages.txt

# --- runtime: the shared libraries those binaries load (libzmq5, libode8, libprotobuf32, ...) ---
FROM debian:12-slim AS runtime
ENV DEBIAN_FRONTEND=noninteractive
COPY --from=build /build/runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update -qq \
 && xargs apt-get install -y -qq --no-install-recommends < /tmp/runtime-packages.txt \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt
COPY --from=build /build/bin/evosun /build/bin/hinton /build/bin/yars /build/bin/isee /usr/local/bin/
COPY deploy/isee-evosun /usr/local/bin/isee-evosun
# Data files are found relative to the working directory, then under ISEE_DATA_DIR.
COPY yars/robots /usr/share/isee/yars/robots
COPY experiments /usr/share/isee/experiments
COPY examples /usr/share/isee/examples
ENV ISEE_DATA_DIR=/usr/share/isee
# An unprivileged user owning the run directory's parent: a new named volume or a PersistentVolume
# with fsGroup 10001 is writable by evosun.
RUN groupadd --gid 10001 isee \
 && useradd --uid 10001 --gid isee --no-create-home --home-dir /var/lib/isee --shell /usr/sbin/nologin isee \
 && mkdir -p /var/lib/isee/run /etc/isee \
 && chown -R isee:isee /var/lib/isee
USER 10001:10001
WORKDIR /var/lib/isee
EXPOSE 5555 5600 5601
CMD ["isee", "--help"]
