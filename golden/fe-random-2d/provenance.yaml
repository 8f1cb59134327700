# Provenance of the golden files in this folder. Regenerate with the command below
# and review the diff like code.
scene: fe-random-2d
tool_version: 0.1.0
commit: 6499547fa18a4f54edacc8dfed443cb2a653993e
toolchain: rustc 1.95.0 (59807616e 2026-04-14)
command: skid golden bless fe-random-2d
seed: 11
numerics_level: ci
