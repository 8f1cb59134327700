//! Finite-element solver for finite-strain hyper-viscoelastic rubber (dissertation §1.8.1,
//! §2.2): the solid-mechanics core the FE hysteresis-friction model is built on.
//!
//! - [`shape`]: Q4 (plane strain) and H8 shape functions and Gauss rules;
//! - [`mesh`]: structured, graded, layered blocks; faces; periodic pairs;
//! - [`constitutive`]: Mooney–Rivlin + Prony (Simo 1987) + Ogden–Roxburgh at a point;
//! - [`element`]: total-Lagrangian elements with the mean-dilatation (Q1/P0) volumetric term;
//! - [`model`]: dofs, Dirichlet and periodic constraints, sparse pattern, parallel assembly;
//! - [`newton`]: Newton–Raphson with line search, step cut-back and energy bookkeeping;
//! - [`footprint`]: a plane-strain tire section inflated and loaded onto the ground.

// Index loops mirror the index notation of the formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod constitutive;
pub mod contact;
pub mod element;
pub mod error;
pub mod footprint;
pub mod mesh;
pub mod model;
pub mod newton;
pub mod shape;
pub mod sliding;
pub mod tensor;
pub mod test_problems;

pub use constitutive::{Branch, Law};
pub use element::Volumetric;
pub use error::FeError;
pub use mesh::{BlockParams, Face, Layer, Mesh};
pub use model::{Amplitude, Dirichlet, FeProblem, Model, NodalLoad, PressureLoad, Tie};
pub use newton::{solve, Factorization, FeNumerics, FeSolution, LinearSolver, StepRecord};
pub use shape::Kind;
