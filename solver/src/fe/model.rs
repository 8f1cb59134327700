//! A finite-element model: mesh, laws, boundary conditions, the equation numbering and the
//! sparse pattern, and the assembly of residual and tangent.
//!
//! Dirichlet dofs carry no equation; a periodic slave dof shares its master's equation
//! (so $u_{slave} = u_{master}$ exactly, and the assembled matrix is the one of the
//! constrained energy). The pattern (lower triangle, for the sparse Cholesky) and its
//! symbolic factorisation are built once and reused by every iteration and step.
//! Element evaluations run in parallel (rayon) in fixed chunks and are scattered in element
//! order, so results do not depend on the thread count.

use faer::sparse::{Pair, SymbolicSparseColMat};
use rayon::prelude::*;

use super::constitutive::Law;
use super::contact::{Contact, SlipState};
use super::element::{evaluate, ElementResult, ElementState, Geometry, Volumetric};
use super::error::FeError;
use super::mesh::Mesh;

/// A prescribed displacement: `value` (m) times the problem's amplitude at time t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dirichlet {
    pub node: usize,
    /// Direction 0 = x, 1 = y, 2 = z.
    pub dof: usize,
    pub value: f64,
    /// Reaction group this constraint reports into.
    pub group: usize,
}

/// A nodal force (N): `value` times the amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodalLoad {
    pub node: usize,
    pub dof: usize,
    pub value: f64,
}

/// Time history a(t) that scales prescribed displacements and loads.
#[derive(Debug, Clone, PartialEq)]
pub enum Amplitude {
    /// a = t / duration up to `duration`, then 1.
    Ramp { duration: f64 },
    /// Piecewise linear through (t, a) points, constant beyond the ends.
    Table(Vec<[f64; 2]>),
    /// a = sin(2πt/period).
    Sine { period: f64 },
}

impl Amplitude {
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Amplitude::Ramp { duration } => (t / duration).min(1.0),
            Amplitude::Table(pts) => {
                if pts.is_empty() {
                    return 0.0;
                }
                if t <= pts[0][0] {
                    return pts[0][1];
                }
                for w in pts.windows(2) {
                    if t <= w[1][0] {
                        let s = (t - w[0][0]) / (w[1][0] - w[0][0]);
                        return w[0][1] + s * (w[1][1] - w[0][1]);
                    }
                }
                pts[pts.len() - 1][1]
            }
            Amplitude::Sine { period } => (2.0 * std::f64::consts::PI * t / period).sin(),
        }
    }
}

/// Everything that defines a solid-mechanics problem.
#[derive(Debug, Clone, PartialEq)]
pub struct FeProblem {
    pub mesh: Mesh,
    /// One law per mesh region.
    pub laws: Vec<Law>,
    pub dirichlet: Vec<Dirichlet>,
    pub loads: Vec<NodalLoad>,
    pub amplitude: Amplitude,
    /// (slave node, master node) pairs, all dofs tied.
    pub periodic: Vec<(usize, usize)>,
    /// Volumetric integration (default: mean dilatation).
    pub volumetric: Volumetric,
    /// Contact with a rigid surface, if any.
    pub contact: Option<Contact>,
    /// Single-dof ties: the dof `dof` of `node` follows the same dof of `master` (a rigid
    /// plate: every top node's vertical dof tied to one, loaded through it).
    pub ties: Vec<Tie>,
    /// Follower pressures on boundary edge chains (2-D; an inflation pressure).
    pub pressure: Vec<PressureLoad>,
}

/// A follower pressure `pressure` (Pa) times the problem's amplitude on a chain of boundary
/// edges of a plane-strain mesh. Each edge (a, b) pushes both of its nodes by
/// $\tfrac12 p\,t\,R(x_b - x_a)$ with $R(d_x, d_y) = (d_y, -d_x)$, t the thickness: the
/// pressure acts on the current edge, on the right of the direction a → b. It is the
/// gradient of the potential $-p\,t\,A$ (A the area the chain sweeps), so its stiffness
/// $-\partial f/\partial x$ is symmetric once assembled over a closed chain, or over an
/// open chain whose two end nodes have at most one free dof each (the blocks
/// $\pm\tfrac12 p t R$ of the interior nodes cancel; [`Model::new`] checks the ends).
#[derive(Debug, Clone, PartialEq)]
pub struct PressureLoad {
    pub edges: Vec<[usize; 2]>,
    pub pressure: f64,
}

/// `u[node].dof = u[master].dof`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tie {
    pub node: usize,
    pub dof: usize,
    pub master: usize,
}

/// Where a dof's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofKind {
    /// Unknown with this equation number.
    Free(usize),
    /// Prescribed: index into the problem's Dirichlet list.
    Prescribed(usize),
}

/// The assembled state at trial displacements.
#[derive(Debug, Clone)]
pub struct Assembly {
    /// Residual of the free equations, f_int − f_ext (N).
    pub residual: Vec<f64>,
    /// Internal force at every dof (reactions at prescribed dofs) (N).
    pub internal: Vec<f64>,
    /// Lower-triangle tangent values in the pattern's order (empty without tangent).
    pub values: Vec<f64>,
    /// K · δu_p on the free equations, when a prescribed increment was given.
    pub coupling: Vec<f64>,
    pub states: Vec<ElementState>,
    pub stored: f64,
    pub mullins: f64,
    pub dissipated: f64,
    pub work: f64,
    /// Viscous dissipation per element so far (J).
    pub element_dissipated: Vec<f64>,
    /// Per contact node: gap φ (m) and contact force t = ⟨λ − εφ⟩ (N).
    pub contact: Vec<(f64, f64)>,
    /// Contact force on the rubber at every dof (N).
    pub contact_force: Vec<f64>,
    /// Follower-pressure force at every dof (N; empty without pressure loads).
    pub pressure_force: Vec<f64>,
    /// Per contact node, with Coulomb friction: the slip state to commit with this
    /// assembly (empty without friction).
    pub slip: Vec<SlipState>,
    /// Energy the frictional interface dissipates over the step to this assembly (J).
    pub interface_dissipated: f64,
    /// The tangent's antisymmetric part (slipping friction): (row, column, a) adds a at
    /// (row, column) and −a at (column, row) of the free equations, row > column; the
    /// lower-triangle `values` hold the symmetric part.
    pub unsymmetric: Vec<(usize, usize, f64)>,
}

impl Assembly {
    /// Largest penetration −φ over the contact nodes that carry force (m; 0 without contact).
    pub fn max_penetration(&self) -> f64 {
        self.contact
            .iter()
            .filter(|c| c.1 > 0.0)
            .map(|c| -c.0)
            .fold(0.0, f64::max)
    }
}

/// The contact state an assembly sees: the Uzawa multipliers (N, one per contact node)
/// and the time that places the rigid surface; and the time of the external loads (that of
/// `f_ext`), at whose amplitude follower pressures are applied (`None`: their full value).
#[derive(Debug, Clone, Copy)]
pub struct ContactInput<'a> {
    pub multipliers: &'a [f64],
    /// Committed slip state per contact node (Coulomb friction; empty: frictionless).
    pub slip: &'a [SlipState],
    pub time: f64,
    pub load_time: Option<f64>,
}

/// Model: problem plus the precomputed numbering, geometry and sparsity pattern.
#[derive(Debug)]
pub struct Model {
    pub problem: FeProblem,
    pub dim: usize,
    pub dofs: Vec<DofKind>,
    pub equations: usize,
    pub geometry: Vec<Geometry>,
    /// Largest element size $V_e^{1/d}$ (m): the length scale of round-off in F.
    pub element_size: f64,
    /// Per element: local (row-major) indices of entries kept in the lower triangle.
    kept: Vec<Vec<u32>>,
    /// Per contact node: the (i, k) dof pairs of its block kept in the lower triangle,
    /// appended to the pattern after the elements' entries.
    contact_kept: Vec<Vec<(usize, usize)>>,
    /// Per pressure edge (loads in order): the local (row, column) pairs of its 4 × 4 block
    /// kept in the lower triangle, appended after the contact entries.
    pressure_kept: Vec<Vec<(usize, usize)>>,
    pub symbolic: SymbolicSparseColMat<usize>,
    /// Per assembled tangent entry (in assembly order): its slot in the CSC value array of
    /// `symbolic` (duplicates share a slot and are summed), so that each iteration scatters
    /// its values into one reused array instead of building a new matrix.
    pub slots: Vec<u32>,
}

/// Elements per parallel work unit (fixed, so that the scatter order never changes).
const CHUNK: usize = 256;

impl Model {
    pub fn new(problem: FeProblem) -> Result<Model, FeError> {
        let mesh = &problem.mesh;
        let dim = mesh.dim();
        let nn = mesh.nodes.len();
        let n_el = mesh.kind.nodes();
        for (e, conn) in mesh.elements.iter().enumerate() {
            if conn.len() != n_el || conn.iter().any(|&a| a >= nn) {
                return Err(FeError::InvalidMesh {
                    reason: format!("element {e} has bad connectivity {conn:?}"),
                });
            }
            if mesh.region[e] >= problem.laws.len() {
                return Err(FeError::InvalidMesh {
                    reason: format!(
                        "element {e} is in region {} but only {} laws are given",
                        mesh.region[e],
                        problem.laws.len()
                    ),
                });
            }
        }
        let mut prescribed: Vec<Option<usize>> = vec![None; nn * dim];
        for (k, d) in problem.dirichlet.iter().enumerate() {
            if d.node >= nn || d.dof >= dim {
                return Err(FeError::InvalidBoundary {
                    reason: format!(
                        "constraint on node {} dof {} is outside the mesh",
                        d.node, d.dof
                    ),
                });
            }
            let slot = &mut prescribed[d.node * dim + d.dof];
            if slot.is_some() {
                return Err(FeError::InvalidBoundary {
                    reason: format!("node {} dof {} is constrained twice", d.node, d.dof),
                });
            }
            *slot = Some(k);
        }
        let mut master: Vec<usize> = (0..nn).collect();
        for &(s, m) in &problem.periodic {
            if s >= nn || m >= nn || s == m {
                return Err(FeError::InvalidBoundary {
                    reason: format!("periodic pair ({s}, {m}) is not two mesh nodes"),
                });
            }
            master[s] = m;
        }
        for &(s, _) in &problem.periodic {
            let mut m = master[s];
            let mut hops = 0;
            while master[m] != m {
                m = master[m];
                hops += 1;
                if hops > nn {
                    return Err(FeError::InvalidBoundary {
                        reason: "periodic pairs form a cycle".into(),
                    });
                }
            }
            master[s] = m;
        }
        let mut tied: Vec<Option<usize>> = vec![None; nn * dim];
        for t in &problem.ties {
            if t.node >= nn || t.master >= nn || t.dof >= dim || t.node == t.master {
                return Err(FeError::InvalidBoundary {
                    reason: format!("tie {t:?} is not two mesh nodes and a dof"),
                });
            }
            let d = t.node * dim + t.dof;
            let m = master[t.master] * dim + t.dof;
            if prescribed[d].is_some() || prescribed[m].is_some() || master[t.node] != t.node {
                return Err(FeError::InvalidBoundary {
                    reason: format!("tie {t:?} joins a prescribed or periodic dof"),
                });
            }
            tied[d] = Some(m);
        }
        if let Some(t) = problem
            .ties
            .iter()
            .find(|t| tied[master[t.master] * dim + t.dof].is_some())
        {
            return Err(FeError::InvalidBoundary {
                reason: format!("tie {t:?}: its master is itself tied (no chains)"),
            });
        }
        let mut dofs = vec![DofKind::Free(usize::MAX); nn * dim];
        let mut equations = 0;
        // Equations numbered in nested-dissection order: the factorisation keeps it.
        for node in mesh.nested_dissection() {
            for i in 0..dim {
                let d = node * dim + i;
                if let Some(k) = prescribed[d] {
                    dofs[d] = DofKind::Prescribed(k);
                } else if master[node] == node && tied[d].is_none() {
                    dofs[d] = DofKind::Free(equations);
                    equations += 1;
                }
            }
        }
        for node in 0..nn {
            if master[node] != node {
                for i in 0..dim {
                    let d = node * dim + i;
                    if prescribed[d].is_none() {
                        dofs[d] = dofs[master[node] * dim + i];
                    }
                }
            }
        }
        for (d, m) in tied.iter().enumerate() {
            if let Some(m) = m {
                dofs[d] = dofs[*m];
            }
        }
        let geometry = mesh
            .elements
            .iter()
            .map(|conn| {
                let x: Vec<[f64; 3]> = conn.iter().map(|&a| mesh.nodes[a]).collect();
                Geometry::new(mesh.kind, &x, mesh.thickness)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let nd = n_el * dim;
        let mut kept = Vec::with_capacity(mesh.elements.len());
        let mut pairs = Vec::new();
        for conn in &mesh.elements {
            let eq: Vec<Option<usize>> = (0..nd)
                .map(|l| match dofs[conn[l / dim] * dim + l % dim] {
                    DofKind::Free(e) => Some(e),
                    DofKind::Prescribed(_) => None,
                })
                .collect();
            let mut k = Vec::new();
            for r in 0..nd {
                for c in 0..nd {
                    if let (Some(er), Some(ec)) = (eq[r], eq[c]) {
                        if er >= ec {
                            k.push((r * nd + c) as u32);
                            pairs.push(Pair { row: er, col: ec });
                        }
                    }
                }
            }
            kept.push(k);
        }
        let mut contact_kept = Vec::new();
        if let Some(c) = &problem.contact {
            for &node in &c.nodes {
                if node >= nn {
                    return Err(FeError::InvalidBoundary {
                        reason: format!("contact node {node} is outside the mesh"),
                    });
                }
                let mut k = Vec::new();
                for i in 0..dim {
                    for j in 0..dim {
                        if let (DofKind::Free(ei), DofKind::Free(ej)) =
                            (dofs[node * dim + i], dofs[node * dim + j])
                        {
                            if ei >= ej {
                                k.push((i, j));
                                pairs.push(Pair { row: ei, col: ej });
                            }
                        }
                    }
                }
                contact_kept.push(k);
            }
        }
        let mut pressure_kept = Vec::new();
        for load in &problem.pressure {
            if dim != 2 {
                return Err(FeError::InvalidBoundary {
                    reason: "pressure loads are implemented for plane-strain meshes only".into(),
                });
            }
            let mut net = vec![0i64; nn];
            for &[a, b] in &load.edges {
                if a >= nn || b >= nn || a == b {
                    return Err(FeError::InvalidBoundary {
                        reason: format!("pressure edge ({a}, {b}) is not two mesh nodes"),
                    });
                }
                net[a] += 1;
                net[b] -= 1;
                let eq = |l: usize| match dofs[[a, b][l / 2] * dim + l % 2] {
                    DofKind::Free(e) => Some(e),
                    DofKind::Prescribed(_) => None,
                };
                let mut k = Vec::new();
                for r in 0..4 {
                    for c in 0..4 {
                        if let (Some(er), Some(ec)) = (eq(r), eq(c)) {
                            if er >= ec {
                                k.push((r, c));
                                pairs.push(Pair { row: er, col: ec });
                            }
                        }
                    }
                }
                pressure_kept.push(k);
            }
            // an end node keeps the block ±½ptR, antisymmetric in its (x, y) dofs
            for (node, _) in net.iter().enumerate().filter(|(_, c)| **c != 0) {
                if let (DofKind::Free(ex), DofKind::Free(ey)) =
                    (dofs[node * dim], dofs[node * dim + 1])
                {
                    if ex != ey {
                        return Err(FeError::InvalidBoundary {
                            reason: format!(
                                "pressure chain end node {node} has two free dofs: its load \
                                 stiffness would not be symmetric (close the chain or hold \
                                 one of its dofs)"
                            ),
                        });
                    }
                }
            }
        }
        if equations == 0 {
            return Err(FeError::InvalidBoundary {
                reason: "every dof is prescribed: nothing to solve".into(),
            });
        }
        let (symbolic, _) = SymbolicSparseColMat::try_new_from_indices(
            equations, equations, &pairs,
        )
        .map_err(|e| FeError::InvalidMesh {
            reason: format!("sparse pattern: {e:?}"),
        })?;
        let slots = crate::sparse::csc_slots(&symbolic, &pairs)
            .map_err(|reason| FeError::InvalidMesh { reason })?;
        let element_size = geometry
            .iter()
            .map(|g| {
                (g.volume / mesh.thickness.powi(if dim == 2 { 1 } else { 0 }))
                    .powf(1.0 / dim as f64)
            })
            .fold(0.0, f64::max);
        Ok(Model {
            contact_kept,
            pressure_kept,
            element_size,
            dim,
            dofs,
            equations,
            geometry,
            kept,
            symbolic,
            slots,
            problem,
        })
    }

    /// Initial element states (undeformed).
    pub fn initial_states(&self) -> Vec<ElementState> {
        let m = &self.problem.mesh;
        m.elements
            .iter()
            .enumerate()
            .map(|(e, _)| {
                let law = &self.problem.laws[m.region[e]];
                ElementState::initial(law, self.geometry[e].dv.len(), self.geometry[e].volume)
            })
            .collect()
    }

    /// Prescribed dof values at time t (full-length vector, zero on free dofs).
    pub fn prescribed_at(&self, t: f64) -> Vec<f64> {
        let a = self.problem.amplitude.at(t);
        let mut u = vec![0.0; self.dofs.len()];
        for d in &self.problem.dirichlet {
            u[d.node * self.dim + d.dof] = d.value * a;
        }
        u
    }

    /// External nodal forces at time t (full length).
    pub fn loads_at(&self, t: f64) -> Vec<f64> {
        let a = self.problem.amplitude.at(t);
        let mut f = vec![0.0; self.dofs.len()];
        for l in &self.problem.loads {
            f[l.node * self.dim + l.dof] += l.value * a;
        }
        f
    }

    /// Assemble at full displacements `u` from the committed `states` over `dt`.
    /// `du_p`, when given, is a prescribed-increment vector whose coupling K_fp·du_p is
    /// returned (for the step predictor).
    pub fn assemble(
        &self,
        u: &[f64],
        states: &[ElementState],
        dt: f64,
        tangent: bool,
        du_p: Option<&[f64]>,
        f_ext: &[f64],
    ) -> Result<Assembly, FeError> {
        let zeros;
        let contact = match &self.problem.contact {
            Some(c) => {
                zeros = vec![0.0; c.nodes.len()];
                Some(ContactInput {
                    multipliers: &zeros,
                    slip: &[],
                    time: 0.0,
                    load_time: None,
                })
            }
            None => None,
        };
        self.assemble_with(u, states, dt, tangent, du_p, f_ext, contact)
    }

    /// [`Model::assemble`] with the contact state (multipliers and times). Pressure loads
    /// take the amplitude at its `load_time`; without a contact state or a load time (plain
    /// [`Model::assemble`]), their full value.
    #[allow(clippy::too_many_arguments)]
    pub fn assemble_with(
        &self,
        u: &[f64],
        states: &[ElementState],
        dt: f64,
        tangent: bool,
        du_p: Option<&[f64]>,
        f_ext: &[f64],
        contact: Option<ContactInput>,
    ) -> Result<Assembly, FeError> {
        let mesh = &self.problem.mesh;
        let dim = self.dim;
        let mut a = Assembly {
            residual: vec![0.0; self.equations],
            internal: vec![0.0; self.dofs.len()],
            values: Vec::new(),
            coupling: vec![0.0; if du_p.is_some() { self.equations } else { 0 }],
            states: Vec::with_capacity(states.len()),
            stored: 0.0,
            mullins: 0.0,
            dissipated: 0.0,
            work: 0.0,
            element_dissipated: Vec::with_capacity(states.len()),
            contact: Vec::new(),
            contact_force: Vec::new(),
            pressure_force: Vec::new(),
            slip: Vec::new(),
            interface_dissipated: 0.0,
            unsymmetric: Vec::new(),
        };
        if tangent {
            a.values.reserve(self.kept.iter().map(|k| k.len()).sum());
        }
        let n_el = mesh.elements.len();
        for start in (0..n_el).step_by(CHUNK * rayon::current_num_threads().max(1)) {
            let end = (start + CHUNK * rayon::current_num_threads().max(1)).min(n_el);
            let results: Vec<Result<ElementResult, FeError>> = (start..end)
                .into_par_iter()
                .with_min_len(CHUNK / 4)
                .map(|e| {
                    let conn = &mesh.elements[e];
                    let mut ue = [0.0; 24];
                    for (a, &n) in conn.iter().enumerate() {
                        ue[a * dim..(a + 1) * dim].copy_from_slice(&u[n * dim..(n + 1) * dim]);
                    }
                    let ue = &ue[..conn.len() * dim];
                    evaluate(
                        mesh.kind,
                        self.problem.volumetric,
                        &self.geometry[e],
                        ue,
                        &self.problem.laws[mesh.region[e]],
                        &states[e],
                        dt,
                        tangent || du_p.is_some(),
                    )
                })
                .collect();
            for (e, r) in (start..end).zip(results) {
                let r = r?;
                let conn = &mesh.elements[e];
                let nd = conn.len() * dim;
                let global = |l: usize| conn[l / dim] * dim + l % dim;
                for l in 0..nd {
                    let g = global(l);
                    a.internal[g] += r.force[l];
                    if let DofKind::Free(eq) = self.dofs[g] {
                        a.residual[eq] += r.force[l];
                    }
                }
                if tangent {
                    // K is symmetric: its column-major slice is also its row-major one.
                    let ks = r.stiffness.as_slice();
                    a.values
                        .extend(self.kept[e].iter().map(|&i| ks[i as usize]));
                }
                if let Some(dp) = du_p {
                    for row in 0..nd {
                        if let DofKind::Free(eq) = self.dofs[global(row)] {
                            let mut s = 0.0;
                            for col in 0..nd {
                                let g = global(col);
                                if matches!(self.dofs[g], DofKind::Prescribed(_)) {
                                    s += r.stiffness[(row, col)] * dp[g];
                                }
                            }
                            a.coupling[eq] += s;
                        }
                    }
                }
                a.stored += r.stored;
                a.mullins += r.mullins;
                a.dissipated += r.dissipated;
                a.work += r.work;
                a.element_dissipated.push(r.dissipated);
                a.states.push(r.state);
            }
        }
        if let (Some(c), Some(ci)) = (&self.problem.contact, contact) {
            a.contact_force = vec![0.0; self.dofs.len()];
            for (j, &node) in c.nodes.iter().enumerate() {
                let x0 = mesh.nodes[node];
                let mut x = [x0[0], x0[1], x0[2]];
                for i in 0..dim {
                    x[i] += u[node * dim + i];
                }
                let (phi, grad, hess) = c.gap(x, dim, ci.time);
                let t = (ci.multipliers[j] - c.penalty * phi).max(0.0);
                a.contact.push((phi, t));
                for i in 0..dim {
                    let g = node * dim + i;
                    a.contact_force[g] = t * grad[i];
                    if let DofKind::Free(eq) = self.dofs[g] {
                        a.residual[eq] -= t * grad[i];
                    }
                }
                // Coulomb friction: T on the rubber, tangent −∂T/∂x split into its
                // symmetric part (the pattern's lower triangle) and antisymmetric part.
                let slip = match ci.slip.get(j) {
                    Some(committed) => c.slip_at(
                        x,
                        dim,
                        ci.time,
                        ci.multipliers[j],
                        committed,
                        (phi, grad, hess),
                    ),
                    None => None,
                };
                if let Some(sr) = &slip {
                    a.slip.push(sr.state);
                    a.interface_dissipated += sr.dissipated;
                    for i in 0..dim {
                        let g = node * dim + i;
                        a.contact_force[g] += sr.force[i];
                        if let DofKind::Free(eq) = self.dofs[g] {
                            a.residual[eq] -= sr.force[i];
                        }
                    }
                    if tangent {
                        for &(i, k) in &self.contact_kept[j] {
                            let (DofKind::Free(ei), DofKind::Free(ek)) =
                                (self.dofs[node * dim + i], self.dofs[node * dim + k])
                            else {
                                continue;
                            };
                            let skew = -0.5 * (sr.derivative[i][k] - sr.derivative[k][i]);
                            if ei > ek && skew != 0.0 {
                                a.unsymmetric.push((ei, ek, skew));
                            }
                        }
                    }
                }
                if tangent {
                    let active = t > 0.0;
                    a.values.extend(self.contact_kept[j].iter().map(|&(i, k)| {
                        let normal = if active {
                            c.penalty * grad[i] * grad[k] - t * hess[i][k]
                        } else {
                            0.0
                        };
                        let tangential = slip
                            .as_ref()
                            .map_or(0.0, |sr| -0.5 * (sr.derivative[i][k] + sr.derivative[k][i]));
                        normal + tangential
                    }));
                }
            }
        }
        if !self.problem.pressure.is_empty() {
            let amp = contact
                .and_then(|ci| ci.load_time)
                .map_or(1.0, |t| self.problem.amplitude.at(t));
            a.pressure_force = vec![0.0; self.dofs.len()];
            let mut kept = self.pressure_kept.iter();
            for load in &self.problem.pressure {
                let c = 0.5 * load.pressure * amp * mesh.thickness;
                for &[na, nb] in &load.edges {
                    let pos = |n: usize, i: usize| mesh.nodes[n][i] + u[n * dim + i];
                    let (dx, dy) = (pos(nb, 0) - pos(na, 0), pos(nb, 1) - pos(na, 1));
                    let f = [c * dy, -c * dx];
                    for node in [na, nb] {
                        for i in 0..2 {
                            let g = node * dim + i;
                            a.pressure_force[g] += f[i];
                            if let DofKind::Free(eq) = self.dofs[g] {
                                a.residual[eq] -= f[i];
                            }
                        }
                    }
                    let block = kept.next().expect("one kept list per pressure edge");
                    if tangent {
                        // K = −∂f/∂x: rows a and b alike, +cR in the a columns, −cR in b's
                        let r = [[0.0, c], [-c, 0.0]];
                        a.values.extend(block.iter().map(|&(row, col)| {
                            let sign = if col < 2 { 1.0 } else { -1.0 };
                            sign * r[row % 2][col % 2]
                        }));
                    }
                }
            }
        }
        for (g, kind) in self.dofs.iter().enumerate() {
            if let DofKind::Free(eq) = kind {
                a.residual[*eq] -= f_ext[g];
            }
        }
        Ok(a)
    }
}
