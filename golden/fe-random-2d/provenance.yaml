# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: fe-random-2d
tool_version: 0.1.0
commit: c005d3dc6f2245edf627beb4e511f8c91c4354e9
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless fe-random-2d
seed: 11
numerics_level: ci
