# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: wet-roughness
tool_version: 0.1.0
commit: 1716d2e12f9e02ba53e358f23b73bc4c67f4bb6a
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless wet-roughness
seed: 314
numerics_level: ci
