# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: wet-smooth-65mph-graded
tool_version: 0.1.0
commit: 5d856f98f39f7806389ef8f5ac1cfbb59561737e
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless wet-smooth-65mph-graded
seed: 1
numerics_level: ci
