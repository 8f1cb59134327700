# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: fe-random-3d
tool_version: 0.1.0
commit: 7c54b37c4fcb260c0f8715d05e1807c1974d4aa6
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless fe-random-3d
seed: 11
numerics_level: ci
