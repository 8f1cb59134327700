//! The FE core's scene procedure (`numerics.fe.procedure: block`): a rubber block (2-D
//! plane-strain section or 3-D block) clamped on its contact face and pressed and sheared
//! by a rigid top plate; its history table, final fields (CSV) and VTK `.vtu` snapshots
//! with a `.pvd` time series for ParaView.

use skid_solver::fe::newton::solve_observed;
use skid_solver::fe::test_problems::block_compression_shear;
use skid_solver::fe::{FeNumerics, FeSolution, Kind, Law, Mesh, Model, Volumetric};
use skid_solver::material::Material;
use skid_solver::SolverError;
use skid_spec::Scene;

use crate::table::Table;

/// A finished block run.
#[derive(Debug, Clone)]
pub struct FeBlockRun {
    pub mesh: Mesh,
    pub solution: FeSolution,
    /// Displacements at every output step (node-major).
    pub history: Vec<Vec<f64>>,
    /// Reference volume per element (m³; per plane-strain thickness in 2-D).
    pub volumes: Vec<f64>,
    /// Top-plate area (m²) and block height (m).
    pub area: f64,
    pub height: f64,
}

/// Run the block procedure of a scene with its resolved rubber.
pub fn run(scene: &Scene, material: &Material) -> Result<FeBlockRun, SolverError> {
    let f = &scene.numerics.fe;
    let law = Law::from_material(material, Some(scene.conditions.temperature))?;
    let (kind, size, divisions) = if f.dimension == 3 {
        (Kind::Hex8, f.block, f.elements)
    } else {
        (
            Kind::Quad4,
            [f.block[0], f.block[2], 0.0],
            [f.elements[0], f.elements[2], 1],
        )
    };
    let mut problem = block_compression_shear(
        kind,
        size,
        divisions,
        f.grading,
        law,
        f.compression,
        f.shear,
    )?;
    if f.dimension == 2 {
        problem.mesh.thickness = f.block[1];
    }
    problem.amplitude = skid_solver::fe::Amplitude::Ramp {
        duration: f.duration,
    };
    problem.volumetric = if f.volumetric == "pointwise" {
        Volumetric::PointWise
    } else {
        Volumetric::MeanDilatation
    };
    let mesh = problem.mesh.clone();
    let model = Model::new(problem)?;
    let numerics = FeNumerics {
        tolerance: f.tolerance,
        ..FeNumerics::default()
    };
    let times: Vec<f64> = (1..=f.steps)
        .map(|k| f.duration * k as f64 / f.steps as f64)
        .collect();
    // Every output step's displacements, for the time series.
    let mut history = Vec::with_capacity(times.len());
    let solution = solve_observed(&model, &numerics, &times, &mut |u: &[f64]| {
        history.push(u.to_vec())
    })?;
    Ok(FeBlockRun {
        area: f.block[0] * f.block[1],
        height: f.block[2],
        volumes: model.geometry.iter().map(|g| g.volume).collect(),
        mesh,
        solution,
        history,
    })
}

const MM: f64 = 1e3;

/// `fe_block.csv` (one row per output step), `fe_nodes.csv` and `fe_elements.csv` (final
/// state).
pub fn tables(run: &FeBlockRun) -> Vec<Table> {
    let dim = run.mesh.dim();
    let h = dim - 1;
    let mut t = Table::new(
        "fe_block",
        &[
            "step",
            "time_s",
            "compression",
            "shear",
            "normal_force_n",
            "shear_force_n",
            "nominal_pressure_pa",
            "external_work_j",
            "stored_energy_j",
            "dissipated_energy_j",
            "mullins_energy_j",
            "energy_balance_error",
            "newton_iterations",
        ],
    );
    for (k, s) in run.solution.steps.iter().enumerate() {
        let u = &run.history[k];
        let normal = -s.reactions[1][h];
        t.push(vec![
            (k + 1).into(),
            s.time.into(),
            (-top_motion(run, u, h) / run.height).into(),
            (top_motion(run, u, 0) / run.height).into(),
            normal.into(),
            s.reactions[1][0].into(),
            (normal / run.area).into(),
            s.external_work.into(),
            s.stored.into(),
            s.dissipated.into(),
            s.mullins.into(),
            s.energy_balance_error().into(),
            s.iterations.into(),
        ]);
    }
    let u = &run.solution.u;
    let mut nodes = Table::new(
        "fe_nodes",
        &["node", "x_mm", "y_mm", "z_mm", "ux_mm", "uy_mm", "uz_mm"],
    );
    for (n, x) in run.mesh.nodes.iter().enumerate() {
        let d = |i: usize| if i < dim { u[n * dim + i] * MM } else { 0.0 };
        nodes.push(vec![
            n.into(),
            (x[0] * MM).into(),
            (x[1] * MM).into(),
            (x[2] * MM).into(),
            d(0).into(),
            d(1).into(),
            d(2).into(),
        ]);
    }
    let mut el = Table::new(
        "fe_elements",
        &[
            "element",
            "region",
            "volume_ratio",
            "pressure_pa",
            "dissipated_energy_j",
            "max_isochoric_energy_j_m3",
        ],
    );
    for (e, s) in run.solution.states.iter().enumerate() {
        let w_max = s.points.iter().map(|p| p.w_max).fold(0.0, f64::max);
        el.push(vec![
            e.into(),
            run.mesh.region[e].into(),
            (s.volume / run.volumes[e]).into(),
            s.pressure.into(),
            run.solution.element_dissipated[e].into(),
            w_max.into(),
        ]);
    }
    vec![t, nodes, el]
}

/// Mean top-face displacement along `axis` (m).
fn top_motion(run: &FeBlockRun, u: &[f64], axis: usize) -> f64 {
    let dim = run.mesh.dim();
    let top = run.mesh.face(skid_solver::fe::Face::Top);
    top.iter().map(|&n| u[n * dim + axis]).sum::<f64>() / top.len() as f64
}

/// One VTK XML UnstructuredGrid (ASCII) of `mesh`: reference points, a `displacement` point
/// vector (ParaView: Warp By Vector) and, with element states, per-cell volume ratio (over
/// the reference `volumes`), pressure and dissipated energy. Shared by the block and the
/// sliding procedures.
pub fn vtu(
    mesh: &Mesh,
    volumes: &[f64],
    u: &[f64],
    cells: Option<&[skid_solver::fe::element::ElementState]>,
) -> String {
    use std::fmt::Write;
    let dim = mesh.dim();
    let (n_pts, n_cells) = (mesh.nodes.len(), mesh.elements.len());
    let (vtk_type, per) = if dim == 2 { (9, 4) } else { (12, 8) };
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(
        s,
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">"
    );
    let _ = writeln!(
        s,
        "<UnstructuredGrid><Piece NumberOfPoints=\"{n_pts}\" NumberOfCells=\"{n_cells}\">"
    );
    let _ = writeln!(
        s,
        "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
    );
    for x in &mesh.nodes {
        let _ = writeln!(s, "{:e} {:e} {:e}", x[0], x[1], x[2]);
    }
    let _ = writeln!(s, "</DataArray></Points>");
    let _ = writeln!(s, "<PointData Vectors=\"displacement\"><DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">");
    for n in 0..n_pts {
        let d = |i: usize| if i < dim { u[n * dim + i] } else { 0.0 };
        let _ = writeln!(s, "{:e} {:e} {:e}", d(0), d(1), d(2));
    }
    let _ = writeln!(s, "</DataArray></PointData>");
    if let Some(states) = cells {
        let _ = writeln!(s, "<CellData Scalars=\"pressure_pa\">");
        let arrays: [(&str, Vec<f64>); 3] = [
            (
                "volume_ratio",
                (0..n_cells)
                    .map(|e| states[e].volume / volumes[e])
                    .collect(),
            ),
            ("pressure_pa", states.iter().map(|st| st.pressure).collect()),
            (
                "dissipated_energy_density_j_m3",
                states
                    .iter()
                    .map(|st| {
                        st.points.iter().map(|p| p.dissipated).sum::<f64>() / st.points.len() as f64
                    })
                    .collect(),
            ),
        ];
        for (name, values) in &arrays {
            let _ = writeln!(
                s,
                "<DataArray type=\"Float64\" Name=\"{name}\" format=\"ascii\">"
            );
            for v in values {
                let _ = writeln!(s, "{v:e}");
            }
            let _ = writeln!(s, "</DataArray>");
        }
        let _ = writeln!(s, "</CellData>");
    }
    let _ = writeln!(
        s,
        "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">"
    );
    for c in &mesh.elements {
        let line: Vec<String> = c.iter().map(|n| n.to_string()).collect();
        let _ = writeln!(s, "{}", line.join(" "));
    }
    let _ = writeln!(
        s,
        "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">"
    );
    for e in 0..n_cells {
        let _ = writeln!(s, "{}", (e + 1) * per);
    }
    let _ = writeln!(
        s,
        "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">"
    );
    for _ in 0..n_cells {
        let _ = writeln!(s, "{vtk_type}");
    }
    let _ = writeln!(s, "</DataArray></Cells>");
    let _ = writeln!(s, "</Piece></UnstructuredGrid></VTKFile>");
    s
}

/// The `.vtu` snapshots (one per output step; cell data on the last) and the `.pvd`
/// collection that orders them in time. `prefix` distinguishes sweep points.
pub fn files(run: &FeBlockRun, prefix: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut pvd = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n",
    );
    let last = run.history.len().saturating_sub(1);
    for (k, u) in run.history.iter().enumerate() {
        let name = format!("{prefix}fe_block_step_{:03}.vtu", k + 1);
        let cells = (k == last).then_some(run.solution.states.as_slice());
        out.push((name.clone(), vtu(&run.mesh, &run.volumes, u, cells)));
        pvd.push_str(&format!(
            "<DataSet timestep=\"{:e}\" file=\"{name}\"/>\n",
            run.solution.steps[k].time
        ));
    }
    pvd.push_str("</Collection>\n</VTKFile>\n");
    out.push((format!("{prefix}fe_block.pvd"), pvd));
    out
}
