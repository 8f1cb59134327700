//! The wet traction model (dissertation ch. 3): a transient Reynolds film between a
//! locked smooth tire and a rough pavement. The dimensionless scales, the Reynolds
//! finite-difference solver, the film forces, the validation geometries with closed forms
//! (including the squeeze-film approach under constant load), the spring-bed tire, and the
//! coupled tire film — tire geometry, mass-conserving cavitation, solid contact below the
//! film threshold, the load balance, steady and transient rough runs (`coupled`, `steady`,
//! `transient`) — with the optional turbulent-film correction (`turbulence`).

pub mod cavitation;
pub mod coupled;
pub mod error;
pub mod forces;
pub mod grading;
pub mod inlet_zone;
pub mod pads;
pub mod reynolds;
pub mod scales;
pub mod spring_bed;
pub mod steady;
pub mod tire;
pub mod transient;
pub mod turbulence;

pub use error::WetError;
pub use forces::{Forces, TireForces};
pub use grading::{Cluster, ClusterError, Grading};
pub use inlet_zone::{inlet_zone, InletZone};
pub use pads::{inclined_pad, squeeze_strip, InclinedPad, PadResult, SqueezeStrip};
pub use reynolds::{Grid, Problem, Wedge};
pub use scales::Scales;
pub use spring_bed::SpringBed;
pub use tire::{FaceConductance, FluxScheme, GradingParams, TireFilm, TireFilmParams};
