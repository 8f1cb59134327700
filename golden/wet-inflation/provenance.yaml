# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: wet-inflation
tool_version: 0.1.0
commit: f0866e4904b539bc60b7c136c786d54a9d57ed4a
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless wet-inflation
seed: 314
numerics_level: ci
