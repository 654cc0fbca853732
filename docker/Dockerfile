# dfnf in two stages: a build stage set up by the same script as a bare machine, and a slim
# runtime stage that holds dfnf-infer, the other command-line tools and the shipped models.
#   docker build -f docker/Dockerfile -t dfnf .
#   docker run --rm -v "$PWD":/data dfnf -i /data/scan.ply -o /data/scan_filtered.ply
#   docker run --rm --entrypoint dfnf-eval dfnf --help
# The development image (sources, the build tree and the test suite) is the build stage:
#   docker build -f docker/Dockerfile --target build -t dfnf-dev .
#   docker run --rm dfnf-dev scripts/test.sh
FROM debian:bookworm AS build
WORKDIR /dfnf
COPY scripts/setup.sh scripts/setup.sh
RUN bash scripts/setup.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN bash scripts/build.sh -DDFNF_BUILD_TESTS=ON -DDFNF_BUILD_BENCH=OFF \
 && cmake --install build --prefix /opt/dfnf \
 && bash docker/runtime_packages.sh /opt/dfnf/bin/* > /opt/dfnf/runtime-packages.txt

FROM debian:bookworm-slim AS runtime
COPY --from=build /opt/dfnf/runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $(cat /tmp/runtime-packages.txt) \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages.txt
COPY --from=build /opt/dfnf/bin/ /usr/local/bin/
COPY --from=build /opt/dfnf/share/ /usr/local/share/
# dfnf-infer finds ../share/dfnf/models/default next to its own folder; the configs are at
# /usr/local/share/dfnf/configs.
WORKDIR /data
ENTRYPOINT ["dfnf-infer"]
CMD ["--help"]
