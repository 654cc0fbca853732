# dfnf on Debian 12, set up by the same script as a bare machine.
#   docker build -f docker/Dockerfile -t dfnf .
#   docker run --rm dfnf scripts/test.sh
FROM debian:bookworm
WORKDIR /dfnf
COPY scripts/setup.sh scripts/setup.sh
RUN bash scripts/setup.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN bash datasets/get_meshes.sh && bash scripts/build.sh -DDFNF_BUILD_TESTS=ON
CMD ["bash", "scripts/demo.sh"]
