# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: hysteresis-footprint
tool_version: 0.1.0
commit: 4523ac81ed2b78de2b8d30c06e94db852a5df7d7
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless hysteresis-footprint
seed: 7
numerics_level: ci
