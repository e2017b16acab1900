# The headless linesail (built without the `gui` feature: no eframe, egui or wgpu) as a slim
# image for cluster jobs: the statically linked binary alone, no shell, no base image to
# pull. scripts/headless-image.sh builds the binary and this image:
#
#   scripts/headless-image.sh linesail-headless      # then:
#   podman run --rm -v "$PWD/out:/out" linesail-headless map f111 \
#     --x flight.aoa_deg=0:40:81 --y pilot.cds_scale=0.25:4:61 --shard 1/16 --part /out/p1.json
#
# The build context is a folder holding that binary as `linesail` (the script makes it).
FROM scratch
COPY linesail /linesail
ENTRYPOINT ["/linesail"]
