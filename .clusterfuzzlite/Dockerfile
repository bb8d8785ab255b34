# ClusterFuzzLite build image for SAMS (https://google.github.io/clusterfuzzlite/build-integration/).
# The targets need MPFR/GMP (the reference), Boost headers (Boost.Multiprecision) and nlohmann-json
# (the CLI's vehicle-file reader); everything else is in the repository.
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y --no-install-recommends \
      libmpfr-dev libgmp-dev libboost-dev nlohmann-json3-dev zip && \
    rm -rf /var/lib/apt/lists/*
COPY . $SRC/sams
WORKDIR $SRC/sams
COPY .clusterfuzzlite/build.sh $SRC/
