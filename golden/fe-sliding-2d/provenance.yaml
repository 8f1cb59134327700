# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: fe-sliding-2d
tool_version: 0.1.0
commit: 233ec176cede844829ddb0873b919ff254124476
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless fe-sliding-2d
seed: 1
numerics_level: ci
