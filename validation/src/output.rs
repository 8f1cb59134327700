//! A scene's output folder: rendered in memory, written to a temporary folder, and
//! renamed into place only when everything succeeded — a failed run leaves no partial
//! folder behind.

use std::path::{Path, PathBuf};

use skid_spec::SceneSet;

use crate::error::RunError;
use crate::plot::{svg, Scale, Series};
use crate::report::set_tables;
use crate::runner::PointResult;
use crate::table::Table;

/// File name and contents.
pub type File = (String, String);

fn hdc_plot(tables: &[Table]) -> Option<String> {
    let h = tables.iter().find(|t| t.name == "hdc")?;
    let l = h.column("lambda_mm");
    let c = h.column("c_z_mm2");
    let mut series = vec![Series::markers(
        "measured C_z",
        l.iter().copied().zip(c.iter().copied()).collect(),
    )];
    let fit = h.column("c_z_fit_mm2");
    if !fit.is_empty() && fit.len() == l.len() {
        series.push(Series::line(
            "two-regime fit",
            l.iter().copied().zip(fit).collect(),
        ));
    }
    Some(svg(
        "Height-difference correlation (eq. 2.24)",
        "lambda (mm)",
        "C_z (mm^2)",
        &series,
        Scale::Log,
        Scale::Log,
    ))
}

/// The first 300 mm of the first row of a point's surface.
pub fn profile_plot(r: &PointResult) -> Option<String> {
    let s = r.surface.as_ref()?;
    let dx = s.dx();
    let row = s.rows()[0];
    let n = ((0.3 / dx) as usize).min(row.len()).min(20_000);
    let pts: Vec<(f64, f64)> = row[..n]
        .iter()
        .enumerate()
        .filter(|(_, z)| z.is_finite())
        .map(|(i, z)| (i as f64 * dx * 1e3, z * 1e3))
        .collect();
    Some(svg(
        "Pavement profile (first row, first 300 mm)",
        "x (mm)",
        "z (mm)",
        &[Series::line("z", pts)],
        Scale::Linear,
        Scale::Linear,
    ))
}

/// The patch pressure of the first speed (the first block of `patch_pressure.csv`'s rows,
/// y-major, x fastest): node positions (mm) and pressure (kPa).
#[derive(Debug, Clone, PartialEq)]
pub struct PatchField {
    pub speed: f64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub pressure_kpa: Vec<f64>,
}

/// [`PatchField`] from a point's tables, if it has a patch pressure.
pub fn first_speed_patch(tables: &[Table]) -> Option<PatchField> {
    let t = tables.iter().find(|t| t.name == "patch_pressure")?;
    let v = t.column("speed_m_s");
    let rows = v.iter().take_while(|&&s| s == v[0]).count();
    Some(PatchField {
        speed: *v.first()?,
        x: t.column("x_mm")[..rows].to_vec(),
        y: t.column("y_mm")[..rows].to_vec(),
        pressure_kpa: t.column("pressure_pa")[..rows]
            .iter()
            .map(|p| p * 1e-3)
            .collect(),
    })
}

/// The contact patch's plots: `footprint.svg`, the FE footprint's contact pressure along the
/// patch (Fig. 2.6's cut), and `patch_pressure.svg`, the pressure the hysteresis model
/// integrates over the patch as a heat map (Fig. 2.9), for the first speed (and the first
/// sweep point) — the CSVs hold every speed.
pub fn patch_plots(tables: &[Table]) -> Vec<File> {
    let mut out = Vec::new();
    if let Some(f) = tables.iter().find(|t| t.name == "footprint") {
        let pts: Vec<(f64, f64)> = f
            .column("x_mm")
            .into_iter()
            .zip(f.column("pressure_pa").into_iter().map(|p| p * 1e-3))
            .collect();
        out.push((
            "footprint.svg".to_owned(),
            svg(
                "FE tire footprint: contact pressure along the patch (Fig. 2.6)",
                "x (mm)",
                "contact pressure (kPa)",
                &[Series::markers("FE footprint, centre section", pts)],
                Scale::Linear,
                Scale::Linear,
            ),
        ));
    }
    if let Some(fp) = first_speed_patch(tables) {
        let nx = fp.y.iter().take_while(|&&yy| yy == fp.y[0]).count().max(1);
        let rows = fp.x.len();
        let tensor = rows > 0 && rows % nx == 0 && (0..rows).all(|k| fp.x[k] == fp.x[k % nx]);
        if tensor {
            let xs = fp.x[..nx].to_vec();
            let ys: Vec<f64> = fp.y.iter().step_by(nx).copied().collect();
            let kpa = &fp.pressure_kpa;
            out.push((
                "patch_pressure.svg".to_owned(),
                crate::plot::heat_maps(
                    &format!(
                        "Contact pressure over the patch, {:.0} mph (Fig. 2.9)",
                        fp.speed / skid_solver::units::MPH
                    ),
                    &xs,
                    &ys,
                    "x (mm)",
                    "y (mm)",
                    &[crate::plot::Field {
                        title: "pressure the hysteresis model integrates".into(),
                        unit: "p (kPa)".into(),
                        values: kpa,
                        log: false,
                    }],
                ),
            ));
        }
    }
    out
}

/// Render every output file of a scene set.
pub fn render(
    set: &SceneSet,
    results: &[PointResult],
    version: &str,
) -> Result<Vec<File>, RunError> {
    render_outputs(set, &crate::report::point_outputs(set, results), version)
}

/// Render from per-point outputs (a single run, or a merge of shards).
pub fn render_outputs(
    set: &SceneSet,
    outputs: &[crate::report::PointOutput],
    version: &str,
) -> Result<Vec<File>, RunError> {
    let mut files = vec![(
        "scene.resolved.yaml".to_owned(),
        skid_spec::emit::resolved_yaml(set, version),
    )];
    let tables = set_tables(set, outputs);
    for t in &tables {
        files.push((format!("{}.csv", t.name), t.to_csv()?));
    }
    let sum = crate::report::summary_of(set, outputs, version);
    files.push((
        "summary.json".to_owned(),
        serde_json::to_string_pretty(&sum).expect("json") + "\n",
    ));
    if let Some(p) = hdc_plot(&tables) {
        files.push(("hdc.svg".to_owned(), p));
    }
    if let Some(t) = tables.iter().find(|t| t.name == "hysteresis") {
        let v: Vec<f64> = t
            .column("speed_m_s")
            .iter()
            .map(|v| v / skid_solver::units::MPH)
            .collect();
        let mu = t.column("mu_hysteresis");
        files.push((
            "mu_speed.svg".to_owned(),
            svg(
                "Hysteresis friction against speed (eq. 2.29 over the patch)",
                "speed (mph)",
                "mu_H",
                &[Series::markers("mu_H", v.into_iter().zip(mu).collect())],
                Scale::Linear,
                Scale::Linear,
            ),
        ));
    }
    if let (Some(e), Some(h)) = (
        tables.iter().find(|t| t.name == "loss_modulus"),
        tables.iter().find(|t| t.name == "hysteresis"),
    ) {
        let w = e.column("omega_rad_s");
        let el = e.column("e_loss_pa");
        let (lo, hi) = el
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let mut series = vec![Series::line(
            "E''",
            w.iter().copied().zip(el.iter().copied()).collect(),
        )];
        let speeds = h.column("speed_m_s");
        for (k, (a, b)) in h
            .column("omega_min_rad_s")
            .iter()
            .zip(h.column("omega_max_rad_s"))
            .enumerate()
        {
            let name = format!("band at {:.0} mph", speeds[k] / skid_solver::units::MPH);
            series.push(Series::line(
                name,
                vec![(*a, lo), (*a, hi), (b, hi), (b, lo)],
            ));
        }
        files.push((
            "loss_modulus.svg".to_owned(),
            svg(
                "Loss modulus over the excited frequency band (Fig. 2.11)",
                "omega (rad/s)",
                "E'' (Pa)",
                &series,
                Scale::Log,
                Scale::Log,
            ),
        ));
    }
    if let Some(p) = outputs.first().and_then(|o| o.profile_svg.clone()) {
        files.push(("profile.svg".to_owned(), p));
    }
    files.extend(patch_plots(&tables));
    for o in outputs {
        files.extend(o.files.iter().cloned());
    }
    Ok(files)
}

/// Write `files` into `out/<name>/`, replacing a previous run's folder, atomically.
pub fn write_atomic(out: &Path, name: &str, files: &[File]) -> Result<PathBuf, RunError> {
    std::fs::create_dir_all(out).map_err(RunError::io(out))?;
    let pid = std::process::id();
    let tmp = out.join(format!(".{name}.partial-{pid}"));
    let fin = out.join(name);
    let result = (|| {
        if tmp.exists() {
            std::fs::remove_dir_all(&tmp).map_err(RunError::io(&tmp))?;
        }
        std::fs::create_dir_all(&tmp).map_err(RunError::io(&tmp))?;
        for (f, text) in files {
            let p = tmp.join(f);
            std::fs::write(&p, text).map_err(RunError::io(&p))?;
        }
        let old = out.join(format!(".{name}.old-{pid}"));
        if fin.exists() {
            std::fs::rename(&fin, &old).map_err(RunError::io(&fin))?;
        }
        std::fs::rename(&tmp, &fin).map_err(RunError::io(&fin))?;
        if old.exists() {
            std::fs::remove_dir_all(&old).map_err(RunError::io(&old))?;
        }
        Ok(fin.clone())
    })();
    if result.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The patch plots come from the footprint and patch-pressure tables: a footprint line
    /// plot, and a heat map of the first speed's patch when its nodes form a tensor grid (no
    /// heat map otherwise — a scattered patch would be drawn on the wrong cells).
    #[test]
    fn patch_plots_from_their_tables() {
        let mut fp = Table::new("footprint", &["x_mm", "pressure_pa"]);
        for i in 0..5 {
            fp.push(vec![(i as f64).into(), 1e5.into()]);
        }
        let patch = |shift: f64| {
            let mut t = Table::new(
                "patch_pressure",
                &["speed_m_s", "x_mm", "y_mm", "pressure_pa"],
            );
            for v in [10.0, 20.0] {
                for j in 0..2 {
                    for i in 0..3 {
                        let x = i as f64 + if j == 1 { shift } else { 0.0 };
                        t.push(vec![v.into(), x.into(), (j as f64).into(), 2e5.into()]);
                    }
                }
            }
            t
        };
        let names = |tables: &[Table]| -> Vec<String> {
            patch_plots(tables).into_iter().map(|f| f.0).collect()
        };
        assert_eq!(
            names(&[fp.clone(), patch(0.0)]),
            vec!["footprint.svg", "patch_pressure.svg"]
        );
        assert_eq!(names(&[fp, patch(0.5)]), vec!["footprint.svg"]);
        let heat = &patch_plots(&[patch(0.0)])[0].1;
        assert!(
            heat.contains("22 mph"),
            "the first speed (10 m/s) in the title"
        );
    }
}
