# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: wet-time-steps
tool_version: 0.1.0
commit: f4940cdd4752950edb42a934a2cd6d94365a1cf5
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless wet-time-steps
seed: 314
numerics_level: ci
