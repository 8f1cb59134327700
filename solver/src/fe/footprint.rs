//! The tire footprint (issue #7, dissertation §2.2.1–2.2.4, Figs. 2.6/2.9): a simplified
//! smooth tire — tread rubber on a stiff belt, inflated and loaded onto a rigid ground —
//! whose contact-pressure distribution over the patch the hysteresis model can take
//! instead of its random or parabolic one. Plane strain in the rolling plane: every force
//! is per metre of tire width.
//!
//! The inflation is a follower pressure on the belt's inner face
//! ([`super::model::PressureLoad`]); the sector's end faces are clamped to a rigid hub that
//! carries the load. Where the belt lies flat on the ground and is in tension T, membrane
//! equilibrium gives the contact pressure $p = p_i - T\kappa = p_i$ (κ = 0 on the flat): the
//! inflation pressure (Clark, *Mechanics of Pneumatic Tires*, NBS Monograph 122, 1971 — the
//! membrane model); the belt's bending and the tread's compliance shape the edges.

use super::constitutive::Law;
use super::element::Volumetric;
use super::mesh::Mesh;
use super::model::{Amplitude, Dirichlet, FeProblem};
use super::newton::FeSolution;

/// Largest membrane footprint length over the tire diameter, W/(p_i·B·2R), that a scene's
/// sector model takes (skid's bound): above it the flattened belt would reach beyond ±53°
/// of the wheel, and the sector (≤ ±85°) would no longer hold the footprint with room.
pub const MAX_FOOTPRINT_RATIO: f64 = 0.8;

/// A plane-strain section of a smooth tire in its rolling plane (issue #7: "a simplified
/// smooth test tire — tread rubber on a stiff belt (ring or cylinder section, 2-D or 3-D),
/// inflated to the test pressure and loaded to the LWST load"): a ring sector of tread
/// (outside, region 0) on a belt (inside, region 1) whose end faces are clamped to a rigid
/// hub, inflated by a follower pressure on the belt's inner face and pressed onto a rigid
/// ground by a load on the hub. Every quantity is per metre of tire width (plane strain).
#[derive(Debug, Clone, PartialEq)]
pub struct TireSection {
    /// Outer (tread surface) radius (m).
    pub radius: f64,
    /// Tread thickness (m).
    pub tread: f64,
    /// Belt thickness (m).
    pub belt: f64,
    /// Half-angle of the sector (rad); it must hold the footprint with room to spare.
    pub half_angle: f64,
    /// Elements around the sector, through the tread and through the belt.
    pub elements: [usize; 3],
    /// Inflation pressure (Pa).
    pub inflation: f64,
    /// Load on the hub per metre of width (N/m).
    pub load: f64,
    /// Inflation and load ramp together over this time (s).
    pub press_time: f64,
}

/// The mesh, loads and contact of a [`TireSection`] on the rigid `ground`, the ground's
/// top 1e-4 of the tread thickness into the tread from the first step (so that contact
/// holds the hub from the start) and `slide` (m) along x after the press at `speed` (m/s;
/// `slide = 0`: press only). The hub is every end-face node's vertical dof tied to one master
/// (the left end's inner node), their horizontal dofs held (reactions: group 0); it carries
/// the load and, upward, the inflation pressure times the sector's inner chord — the
/// pressure on the rim that closes the tire, so that the ground carries exactly the load.
/// Returns the problem and the tread-surface nodes in order around the sector.
pub fn tire_section(
    tread: Law,
    belt: Law,
    p: &TireSection,
    ground: super::contact::Obstacle,
    slide: f64,
    speed: f64,
) -> Result<(FeProblem, Vec<usize>), crate::SolverError> {
    use super::contact::Contact;
    use super::model::{NodalLoad, PressureLoad, Tie};
    let [na, nt, nb] = p.elements;
    let valid = p.radius > p.tread + p.belt
        && p.tread > 0.0
        && p.belt > 0.0
        && p.half_angle > 0.0
        && p.half_angle < 0.5 * std::f64::consts::PI
        && na >= 2
        && nt >= 1
        && nb >= 1;
    if !valid {
        return Err(crate::SolverError::OutOfRange {
            parameter: "fe.tire_section",
            value: p.radius,
            allowed: "radius > tread + belt > 0, 0 < half-angle < 90°, ≥ 2 elements around and ≥ 1 through each layer".into(),
        });
    }
    // node rows: the tread's nt from the surface, then the belt's nb
    let depths: Vec<f64> = (0..=nt + nb)
        .map(|row| {
            if row <= nt {
                row as f64 * p.tread / nt as f64
            } else {
                p.tread + (row - nt) as f64 * p.belt / nb as f64
            }
        })
        .collect();
    let regions: Vec<usize> = (0..nt + nb).map(|k| usize::from(k >= nt)).collect();
    let mesh = Mesh::ring(
        p.radius,
        &depths,
        &regions,
        [-p.half_angle, p.half_angle],
        na,
        [0.0, p.radius],
    )?;
    let nx = na + 1;
    let top = nt + nb;
    let id = |i: usize, j: usize| i + nx * j;
    let hub = id(0, top);
    let ends: Vec<usize> = (0..=top).flat_map(|j| [id(0, j), id(na, j)]).collect();
    let dirichlet = ends
        .iter()
        .map(|&node| Dirichlet {
            node,
            dof: 0,
            value: 0.0,
            group: 0,
        })
        .collect();
    let ties = ends
        .iter()
        .filter(|&&n| n != hub)
        .map(|&node| Tie {
            node,
            dof: 1,
            master: hub,
        })
        .collect();
    let inner_radius = p.radius - p.tread - p.belt;
    let chord = 2.0 * inner_radius * p.half_angle.sin();
    let surface: Vec<usize> = (0..nx).map(|i| id(i, 0)).collect();
    let h = p.radius * 2.0 * p.half_angle / na as f64;
    let pre = 1e-4 * p.tread;
    let t_end = p.press_time + if slide > 0.0 { slide / speed } else { 0.0 };
    let contact = Contact {
        nodes: surface.clone(),
        obstacle: ground,
        motion: vec![
            [0.0, 0.0, 0.0, pre],
            [p.press_time, 0.0, 0.0, pre],
            [t_end.max(p.press_time * (1.0 + 1e-12)), slide, 0.0, pre],
        ],
        penalty: Contact::auto_penalty(tread.instantaneous_shear_modulus(), h, 2, 1.0),
        tolerance: 1e-3 * pre,
        max_updates: 30,
        coulomb: None,
    };
    let problem = FeProblem {
        mesh,
        laws: vec![tread, belt],
        dirichlet,
        loads: vec![NodalLoad {
            node: hub,
            dof: 1,
            value: -p.load + p.inflation * chord,
        }],
        amplitude: Amplitude::Ramp {
            duration: p.press_time,
        },
        periodic: Vec::new(),
        volumetric: Volumetric::MeanDilatation,
        contact: Some(contact),
        ties,
        pressure: vec![PressureLoad {
            edges: (0..na).map(|i| [id(i, top), id(i + 1, top)]).collect(),
            pressure: p.inflation,
        }],
    };
    Ok((problem, surface))
}

/// The contact pressure along the footprint: per tread-surface node in contact, its
/// deformed x (m) and its contact force over its tributary length (half the distance to
/// its neighbours, deformed) (Pa).
#[derive(Debug, Clone, PartialEq)]
pub struct Footprint {
    pub x: Vec<f64>,
    pub pressure: Vec<f64>,
    /// Total contact force (N per metre of width).
    pub load: f64,
    /// Distance between the first and last node in contact (m).
    pub length: f64,
}

/// The [`Footprint`] of a solved [`tire_section`] (`surface` its tread-surface nodes, in
/// order; the contact's final forces in `sol.contact` are in the same order). `None` when no
/// node is in contact.
pub fn footprint(sol: &FeSolution, mesh: &Mesh, surface: &[usize]) -> Option<Footprint> {
    let dim = mesh.dim();
    let xs: Vec<f64> = surface
        .iter()
        .map(|&n| mesh.nodes[n][0] + sol.u[n * dim])
        .collect();
    let (mut x, mut pressure) = (Vec::new(), Vec::new());
    for (k, c) in sol.contact.iter().enumerate() {
        if c.1 > 0.0 {
            let lo = xs[k.saturating_sub(1)];
            let hi = xs[(k + 1).min(xs.len() - 1)];
            x.push(xs[k]);
            pressure.push(c.1 / (0.5 * (hi - lo)) / mesh.thickness);
        }
    }
    let length = x.last()? - x.first()?;
    Some(Footprint {
        load: sol.contact.iter().map(|c| c.1).sum::<f64>() / mesh.thickness,
        x,
        pressure,
        length,
    })
}
