//! From results to what users read: one table per analysis (CSV, units in the column
//! names), the scalar summary (summary.json) and plots.

use serde_json::{json, Map, Value};
use skid_solver::indices::{HydroplaningEstimate, IfiPoint};
use skid_solver::texture::{fit, TextureStats};
use skid_solver::units::{KM_H, MPH};
use skid_spec::quantity::Dimension;
use skid_spec::{Analysis, SceneSet};

use crate::runner::PointResult;
use crate::table::{Cell, Table};

/// Column name and SI→column scale of a swept parameter, units in the name.
pub fn sweep_column(path: &str, dim: Dimension) -> (String, f64) {
    let (suffix, scale) = match dim {
        Dimension::Length => ("mm", 1e3),
        Dimension::Speed => ("m_s", 1.0),
        Dimension::Pressure => ("kpa", 1e-3),
        Dimension::Force => ("n", 1.0),
        Dimension::Time => ("s", 1.0),
        Dimension::Temperature => ("k", 1.0),
        Dimension::Viscosity => ("mpa_s", 1e3),
        Dimension::Density => ("kg_m3", 1.0),
        Dimension::Dimensionless => ("", 1.0),
    };
    let base = path.replace('.', "_");
    (
        if suffix.is_empty() {
            base
        } else {
            format!("{base}_{suffix}")
        },
        scale,
    )
}

const MM: f64 = 1e3;

fn texture_tables(t: &TextureStats) -> Vec<Table> {
    let mut s = Table::new(
        "texture",
        &[
            "mpd_mm",
            "etd_mm",
            "rq_mm",
            "m0_mm2",
            "m2",
            "m4_per_mm2",
            "alpha",
            "summit_sd_mm",
            "summit_density_per_mm2",
            "summit_radius_mm",
            "fractal_dimension",
            "xi_par_mm",
            "xi_perp_mm",
            "lambda_min_mm",
            "hdc_fit_rms_log_residual",
            "mpd_valid",
            "mpd_segments",
        ],
    );
    let f = t.fit.as_ref();
    s.push(vec![
        (t.mpd * MM).into(),
        (t.etd * MM).into(),
        (t.rq * MM).into(),
        (t.moments.m0 * MM * MM).into(),
        t.moments.m2.into(),
        (t.moments.m4 / (MM * MM)).into(),
        t.summits.alpha.into(),
        (t.summits.summit_sd * MM).into(),
        (t.summits.summit_density / (MM * MM)).into(),
        (t.summits.summit_radius * MM).into(),
        f.map(|f| f.fractal_dimension).into(),
        f.map(|f| f.xi_par * MM).into(),
        f.map(|f| f.xi_perp * MM).into(),
        (t.lambda_min * MM).into(),
        f.map(|f| f.rms_log_residual).into(),
        t.mpd_rows.iter().all(|r| r.valid).into(),
        t.mpd_rows
            .iter()
            .map(|r| r.segments.len())
            .sum::<usize>()
            .into(),
    ]);
    let mut h = Table::new("hdc", &["lambda_mm", "c_z_mm2", "c_z_fit_mm2"]);
    for &(l, c) in &t.hdc {
        let fitted = f.map(|f| {
            fit::model(
                3.0 - f.fractal_dimension,
                f.xi_par,
                f.xi_perp * f.xi_perp,
                l,
            ) * MM
                * MM
        });
        h.push(vec![(l * MM).into(), (c * MM * MM).into(), fitted.into()]);
    }
    let mut g = Table::new(
        "mpd_segments",
        &[
            "row",
            "segment",
            "start_mm",
            "length_mm",
            "msd_mm",
            "dropout_fraction",
            "spike_fraction",
            "valid",
        ],
    );
    for (i, r) in t.mpd_rows.iter().enumerate() {
        for (j, sg) in r.segments.iter().enumerate() {
            g.push(vec![
                i.into(),
                j.into(),
                (sg.start * MM).into(),
                (sg.length * MM).into(),
                (sg.msd * MM).into(),
                sg.dropout_fraction.into(),
                sg.spike_fraction.into(),
                sg.valid.into(),
            ]);
        }
    }
    vec![s, h, g]
}

fn hydroplaning_table(h: &[HydroplaningEstimate]) -> Table {
    let mut t = Table::new(
        "hydroplaning",
        &[
            "method",
            "speed_mph",
            "speed_km_h",
            "speed_m_s",
            "in_range",
            "note",
        ],
    );
    for e in h {
        t.push(vec![
            e.method.name().into(),
            (e.speed / MPH).into(),
            (e.speed / KM_H).into(),
            e.speed.into(),
            e.in_range.into(),
            e.note.clone().into(),
        ]);
    }
    t
}

fn ifi_table(points: &[IfiPoint]) -> Table {
    let mut t = Table::new("ifi", &["speed_km_h", "friction", "sp_km_h", "fr60", "f60"]);
    for p in points {
        t.push(vec![
            p.speed_km_h.into(),
            p.friction.into(),
            p.sp_km_h.into(),
            p.fr60.into(),
            p.f60.into(),
        ]);
    }
    t
}

fn hysteresis_tables(sc: &skid_spec::Scene, r: &PointResult) -> Vec<Table> {
    let (Some(h), Some(m)) = (&r.hysteresis, &r.material) else {
        return Vec::new();
    };
    let t = sc.conditions.temperature;
    let tc = t - skid_solver::units::CELSIUS_ZERO;
    // the patch's mean pressure: over the FE footprint's length when it set the patch
    let nominal = sc
        .tire
        .as_ref()
        .map(|t| {
            let length = r.footprint.as_ref().map_or(t.patch_length, |f| f.length);
            t.load / (length * t.width)
        })
        .unwrap_or(0.0);
    let mut a = Table::new(
        "hysteresis",
        &[
            "speed_m_s",
            "temperature_c",
            "pressure_pa",
            "mu_hysteresis",
            "skid_number",
            "penetration_mm",
            "contact_area_ratio",
            "omega_min_rad_s",
            "omega_max_rad_s",
            "quadrature_error",
        ],
    );
    let mut p = Table::new(
        "patch_pressure",
        &["speed_m_s", "x_mm", "y_mm", "pressure_pa"],
    );
    for (&v, res) in sc.conditions.speeds.iter().zip(h) {
        a.push(vec![
            v.into(),
            tc.into(),
            nominal.into(),
            res.mu.into(),
            skid_solver::indices::skid_number(res.mu).into(),
            (res.penetration * MM).into(),
            res.contact_area_ratio.into(),
            res.omega_min.into(),
            res.omega_max.into(),
            res.quadrature_error.into(),
        ]);
        let (dx, dy) = res.element;
        for (k, &sig) in res.pressure.iter().enumerate() {
            let (i, j) = (k % res.nx, k / res.nx);
            p.push(vec![
                v.into(),
                (((i as f64 + 0.5) * dx - 0.5 * dx * res.nx as f64) * MM).into(),
                (((j as f64 + 0.5) * dy - 0.5 * dy * res.ny as f64) * MM).into(),
                sig.into(),
            ]);
        }
    }
    let lo = h.iter().map(|x| x.omega_min).fold(f64::INFINITY, f64::min) / 10.0;
    let hi = h.iter().map(|x| x.omega_max).fold(0.0, f64::max) * 10.0;
    let mut e = Table::new(
        "loss_modulus",
        &["omega_rad_s", "e_storage_pa", "e_loss_pa"],
    );
    let n = ((hi / lo).log10() * 20.0).ceil() as usize;
    for k in 0..=n {
        let w = lo * (hi / lo).powf(k as f64 / n as f64);
        if let (Ok(s), Ok(l)) = (m.storage_at(w, t), m.loss_at(w, t)) {
            e.push(vec![w.into(), s.into(), l.into()]);
        }
    }
    let mut tables = vec![a, p, e];
    if let Some(f) = &r.footprint {
        tables.push(crate::fe_footprint::table(f));
    }
    tables
}

/// wet.csv and film_pressure.csv for a validation geometry.
fn film_tables(sc: &skid_spec::Scene, r: &PointResult) -> Vec<Table> {
    let Some(film) = &r.film else {
        return Vec::new();
    };
    let mut columns = crate::wet_tire::WET_COLUMNS.to_vec();
    columns.push("per_unit_width");
    let mut t = Table::new("wet", &columns);
    let (width, pad) = match sc.numerics.wet.geometry {
        skid_spec::WetGeometry::InclinedPad(p) => (p.width, true),
        skid_spec::WetGeometry::SqueezeStrip(s) => (s.width, false),
        skid_spec::WetGeometry::Tire => (None, false),
    };
    let depth = sc.water.as_ref().map(|w| w.depth * MM);
    let mut p = Table::new(
        "film_pressure",
        &["speed_m_s", "x_mm", "y_mm", "pressure_pa"],
    );
    for (k, res) in film.iter().enumerate() {
        let v = if pad {
            sc.conditions.speeds[k] * sc.conditions.slip
        } else {
            0.0
        };
        let f = res.forces;
        let total = f.viscous_drag + f.pressure_drag;
        t.push(vec![
            v.into(),
            depth.into(),
            Cell::Missing,
            width.map(|w| w * MM).into(),
            0.0.into(),
            f.lift.into(),
            f.lift.into(),
            0.0.into(),
            f.viscous_drag.into(),
            f.pressure_drag.into(),
            total.into(),
            (total / f.lift).into(),
            (res.min_film * MM).into(),
            Cell::Missing,
            true.into(),
            1usize.into(),
            width.is_none().into(),
        ]);
        let (nxn, nyn) = res.grid.shape();
        for j in 0..nyn {
            for i in 0..nxn {
                p.push(vec![
                    v.into(),
                    (res.grid.x(i) * res.scales.a * MM).into(),
                    (res.grid.y(j) * res.scales.a * MM).into(),
                    (res.pressure[j * nxn + i] * res.scales.p_h).into(),
                ]);
            }
        }
    }
    vec![t, p]
}

/// Tables of one point (`sc`: the scene point, for analyses that report its conditions).
pub fn point_tables(sc: Option<&skid_spec::Scene>, r: &PointResult) -> Vec<Table> {
    let mut v = Vec::new();
    if let Some(sc) = sc {
        v.extend(hysteresis_tables(sc, r));
        v.extend(film_tables(sc, r));
    }
    if let Some(t) = &r.texture {
        v.extend(texture_tables(t));
    }
    if let Some(h) = &r.hydroplaning {
        v.push(hydroplaning_table(h));
    }
    if let Some(i) = &r.ifi {
        v.push(ifi_table(i));
    }
    if let Some(fe) = &r.fe_block {
        v.extend(crate::fe_block::tables(fe));
    }
    if let Some(fe) = &r.fe_sliding {
        v.push(crate::fe_sliding::table(fe));
        v.push(crate::fe_sliding::contact_table(fe));
    }
    if let (Some(sc), Some(w), Some(surface)) = (sc, &r.wet, &r.surface) {
        let mu: Option<Vec<f64>> = r
            .hysteresis
            .as_ref()
            .map(|h| h.iter().map(|p| p.mu).collect());
        v.extend(crate::wet_tire::tables(sc, surface, w, mu.as_deref()));
    }
    v
}

/// What one scene point contributes to the outputs: its tables, its summary scalars, the
/// stages that ran, why requested analyses were unavailable, and (point 0) the profile
/// plot. A single run and a merge of shards both render from these.
#[derive(Debug, Clone, PartialEq)]
pub struct PointOutput {
    pub tables: Vec<Table>,
    pub analyses: Map<String, Value>,
    pub stages: Vec<String>,
    pub unavailable: Vec<Value>,
    pub profile_svg: Option<String>,
    /// Further files of this point (FE `.vtu` snapshots and their `.pvd`), named with a
    /// per-point prefix when the scene sweeps.
    pub files: Vec<(String, String)>,
}

/// The output of point `k` of a set (the profile plot comes from point 0 only). In a sweep
/// (`swept`) every point's further files carry the prefix `point_NNN_` (NNN = k, from 000),
/// so that no point's files go unmarked; a single scene's files have none.
pub fn point_output(sc: &skid_spec::Scene, k: usize, swept: bool, r: &PointResult) -> PointOutput {
    PointOutput {
        tables: point_tables(Some(sc), r),
        analyses: point_analyses(sc, r),
        stages: r.stages.iter().map(|s| s.name().to_owned()).collect(),
        unavailable: r
            .unavailable
            .iter()
            .map(|u| json!({ "analysis": u.analysis.name(), "status": u.status, "message": u.message }))
            .collect(),
        profile_svg: if k == 0 { crate::output::profile_plot(r) } else { None },
        files: {
            let prefix = if swept { format!("point_{k:03}_") } else { String::new() };
            let mut f = r
                .fe_block
                .as_ref()
                .map(|fe| crate::fe_block::files(fe, &prefix))
                .unwrap_or_default();
            if let Some(s) = &r.fe_sliding {
                f.extend(crate::fe_sliding::files(s, &prefix));
            }
            if let Some(w) = &r.wet {
                f.extend(crate::wet_tire::files(w, &prefix));
            }
            f
        },
    }
}

/// The outputs of every point of a set.
pub fn point_outputs(set: &SceneSet, results: &[PointResult]) -> Vec<PointOutput> {
    set.points
        .iter()
        .zip(results)
        .enumerate()
        .map(|(k, (sc, r))| point_output(sc, k, set.sweep.is_some(), r))
        .collect()
}

/// Tables of a scene set: with a sweep, each point's rows carry the swept value in a
/// leading column and the points are concatenated in sweep order.
pub fn set_tables(set: &SceneSet, outputs: &[PointOutput]) -> Vec<Table> {
    let Some(sw) = &set.sweep else {
        return outputs[0].tables.clone();
    };
    let (col, scale) = sweep_column(&sw.path, sw.dimension);
    let mut out: Vec<Table> = Vec::new();
    for (o, &v) in outputs.iter().zip(&sw.values) {
        for t in o.tables.iter().cloned() {
            let t = t.with_leading(&col, v * scale);
            match out.iter_mut().find(|o| o.name == t.name) {
                Some(o) => o.extend(t),
                None => out.push(t),
            }
        }
    }
    out
}

fn scalars(t: &Table) -> Map<String, Value> {
    let mut m = Map::new();
    if let Some(row) = t.rows.first() {
        for (c, cell) in t.columns.iter().zip(row) {
            let v = match cell {
                Cell::Num(x) => json!(x),
                Cell::Int(x) => json!(x),
                Cell::Bool(b) => json!(b),
                Cell::Text(s) => json!(s),
                Cell::Missing => Value::Null,
            };
            m.insert(c.clone(), v);
        }
    }
    m
}

/// Scalar results of one point, per analysis.
fn point_analyses(set_point: &skid_spec::Scene, r: &PointResult) -> Map<String, Value> {
    let mut a = Map::new();
    for an in &set_point.analyses {
        let v = match an {
            Analysis::Texture => r
                .texture
                .as_ref()
                .map(|t| Value::Object(scalars(&texture_tables(t)[0]))),
            Analysis::Hydroplaning => r.hydroplaning.as_ref().map(|h| {
                let mut m = Map::new();
                for e in h {
                    m.insert(
                        format!("{}_speed_mph", e.method.name()),
                        json!(e.speed / MPH),
                    );
                    m.insert(format!("{}_in_range", e.method.name()), json!(e.in_range));
                }
                Value::Object(m)
            }),
            Analysis::Hysteresis => r.hysteresis.as_ref().map(|h| {
                json!({
                    "mu_hysteresis": h.iter().map(|x| x.mu).collect::<Vec<_>>(),
                    "skid_number": h.iter().map(|x| skid_solver::indices::skid_number(x.mu)).collect::<Vec<_>>(),
                    "speed_m_s": set_point.conditions.speeds,
                    "pressure_distribution": set_point.numerics.hysteresis.pressure,
                })
            }),
            Analysis::Wet if r.wet.is_some() => r.wet.as_ref().map(|w| {
                json!({
                    "geometry": "tire",
                    "speed_m_s": w.iter().map(|p| p.speed).collect::<Vec<_>>(),
                    "total_drag_n": w.iter().map(|p| p.forces.map(|f| f.total_drag())).collect::<Vec<_>>(),
                    "contact_load_n": w.iter().map(|p| p.forces.map(|f| f.contact_load)).collect::<Vec<_>>(),
                    "contact_form_drag_n": w.iter().map(|p| p.forces.map(|f| f.contact_form_drag)).collect::<Vec<_>>(),
                    "energy_balance_error": w.iter().map(|p| p.energy.map(|e| e.relative_error())).collect::<Vec<_>>(),
                    "converged": w.iter().map(|p| p.error.is_none()).collect::<Vec<_>>(),
                    "errors": w.iter().map(|p| p.error.as_ref().map(|e| e.to_string())).collect::<Vec<_>>(),
                    "failures": w.iter().map(|p| p.error.as_ref().map(wet_failure)).collect::<Vec<_>>(),
                    "field_step": w.iter().map(|p| p.field.as_ref().map(|f| f.step)).collect::<Vec<_>>(),
                    "halved_steps": w.iter().map(|p| p.halving.map(|h| h.0)).collect::<Vec<_>>(),
                    "deepest_halving": w.iter().map(|p| p.halving.map(|h| h.1)).collect::<Vec<_>>(),
                })
            }),
            Analysis::Wet => r.film.as_ref().map(|f| {
                json!({
                    "geometry": match set_point.numerics.wet.geometry {
                        skid_spec::WetGeometry::InclinedPad(_) => "inclined_pad",
                        skid_spec::WetGeometry::SqueezeStrip(_) => "squeeze_strip",
                        skid_spec::WetGeometry::Tire => "tire",
                    },
                    "lift_n": f.iter().map(|x| x.forces.lift).collect::<Vec<_>>(),
                    "nodes": f.first().map(|x| x.grid.len()),
                    "total_drag_n": f.iter().map(|x| x.forces.viscous_drag + x.forces.pressure_drag).collect::<Vec<_>>(),
                })
            }),
            Analysis::Fe if r.fe_sliding.is_some() => r.fe_sliding.as_ref().map(|pts| {
                json!({
                    "procedure": "sliding",
                    "speed_m_s": pts.iter().map(|p| p.speed).collect::<Vec<_>>(),
                    "mu_energy": pts.iter().map(|p| p.friction.mu_energy).collect::<Vec<_>>(),
                    "mu_force": pts.iter().map(|p| p.friction.mu_force).collect::<Vec<_>>(),
                })
            }),
            Analysis::Fe => r.fe_block.as_ref().and_then(|fe| {
                let last = fe.solution.steps.last()?;
                let h = fe.mesh.dim() - 1;
                Some(json!({
                    "procedure": "block",
                    "normal_force_n": -last.reactions[1][h],
                    "shear_force_n": last.reactions[1][0],
                    "dissipated_energy_j": last.dissipated,
                    "energy_balance_error": last.energy_balance_error(),
                    "elements": fe.mesh.elements.len(),
                    "cutbacks": fe.solution.cutbacks,
                }))
            }),
            Analysis::Ifi => r.ifi.as_ref().map(|p| {
                json!({
                    "f60": p.iter().map(|x| x.f60).collect::<Vec<_>>(),
                    "sp_km_h": p.first().map(|x| x.sp_km_h),
                })
            }),
        };
        let v = v.unwrap_or_else(|| {
            let u = r.unavailable.iter().find(|u| u.analysis == *an);
            json!({
                "status": u.map_or("not_implemented", |u| u.status),
                "message": u.map(|u| u.message.clone()).unwrap_or_default(),
            })
        });
        a.insert(an.name().to_owned(), v);
    }
    a
}

/// summary.json: scene, version, seed, stages that ran, and per-analysis scalars
/// (per sweep point when the scene sweeps).
pub fn summary(set: &SceneSet, results: &[PointResult], version: &str) -> Value {
    summary_of(set, &point_outputs(set, results), version)
}

/// summary.json from per-point outputs.
pub fn summary_of(set: &SceneSet, outputs: &[PointOutput], version: &str) -> Value {
    let sc = &set.base;
    let stages = &outputs[0].stages;
    let mut m = Map::new();
    m.insert("scene".into(), json!(sc.name));
    m.insert("title".into(), json!(sc.title));
    m.insert("version".into(), json!(version));
    m.insert("seed".into(), json!(sc.pavement.seed));
    m.insert(
        "level".into(),
        json!(if sc.numerics.level == skid_spec::Level::Ci {
            "ci"
        } else {
            "full"
        }),
    );
    m.insert("stages".into(), json!(stages));
    match &set.sweep {
        None => {
            m.insert(
                "analyses".into(),
                Value::Object(outputs[0].analyses.clone()),
            );
        }
        Some(sw) => {
            let (col, scale) = sweep_column(&sw.path, sw.dimension);
            m.insert("sweep".into(), json!({ "path": sw.path, "column": col, "values": sw.values.iter().map(|v| v * scale).collect::<Vec<_>>() }));
            let pts: Vec<Value> = outputs
                .iter()
                .map(|o| Value::Object(o.analyses.clone()))
                .collect();
            m.insert("points".into(), Value::Array(pts.clone()));
            m.insert(
                "analyses".into(),
                pts.into_iter().next().unwrap_or(Value::Null),
            );
        }
    }
    if let Some(t) = &sc.tire {
        m.insert("tire".into(), json!({ "patch_length_mm": t.patch_length * MM, "patch_length_derived": t.patch_length_derived }));
    }
    m.insert(
        "unavailable".into(),
        Value::Array(outputs[0].unavailable.clone()),
    );
    Value::Object(m)
}

/// A failed tire-film solve as data for `summary.json` (the `failures` entry of its speed):
/// the error's kind and fields, residual histories included, a fallback's failures nested
/// (`errors` holds the same as one message). A non-finite history entry is JSON `null`.
fn wet_failure(e: &skid_solver::wet::WetError) -> Value {
    use skid_solver::wet::WetError;
    match e {
        WetError::NotConverged {
            stage,
            step,
            lambda,
            iterations,
            residual,
            history,
            stalled,
        } => json!({
            "kind": "not_converged",
            "stage": stage,
            "step": step,
            "lambda": lambda,
            "iterations": iterations,
            "residual": residual,
            "history": history,
            "stalled": stalled,
        }),
        WetError::MarchFailed {
            steps,
            dt,
            steady_residual,
            history,
            iterations,
            last,
        } => json!({
            "kind": "march_failed",
            "steps": steps,
            "dt": dt,
            "steady_residual": steady_residual,
            "steady_history": history,
            "iterations": iterations,
            "last": wet_failure(last),
        }),
        WetError::FallbackFailed {
            continuation,
            march,
        } => json!({
            "kind": "fallback_failed",
            "continuation": wet_failure(continuation),
            "march": wet_failure(march),
        }),
        WetError::Singular { reason } => json!({ "kind": "singular", "reason": reason }),
        WetError::NoInletZone { largest_rise } => {
            json!({ "kind": "no_inlet_zone", "largest_rise_pa_per_m": largest_rise })
        }
        WetError::InvalidInput {
            parameter,
            value,
            allowed,
        } => json!({
            "kind": "invalid_input",
            "parameter": parameter,
            "value": value,
            "allowed": allowed,
        }),
    }
}

/// A failed fallback as the solver returns it, for the tests of what reports it: a steady
/// start's `NotConverged` (residual and last history entry NaN, stopped as stalled) and a four-step march whose
/// last solve was singular.
#[cfg(test)]
pub(crate) fn failed_fallback() -> skid_solver::wet::WetError {
    use skid_solver::wet::WetError;
    WetError::FallbackFailed {
        continuation: Box::new(WetError::NotConverged {
            stage: "steady",
            step: 0,
            lambda: 2e-5,
            iterations: 1,
            residual: f64::NAN,
            history: vec![3.0, f64::NAN],
            stalled: true,
        }),
        march: Box::new(WetError::MarchFailed {
            steps: 4,
            dt: 0.25,
            steady_residual: 0.5,
            history: vec![2.0, 0.5],
            iterations: 7,
            last: Box::new(WetError::Singular {
                reason: "no pivot".into(),
            }),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A failed fallback's two failures nest in `summary.json` as the error nests, every
    /// field kept, and a non-finite history entry becomes `null` (JSON has no NaN).
    #[test]
    fn wet_failure_nests_a_failed_fallback() {
        let v = wet_failure(&failed_fallback());
        assert_eq!(v["kind"], json!("fallback_failed"));
        assert_eq!(v["continuation"]["kind"], json!("not_converged"));
        assert_eq!(v["continuation"]["history"], json!([3.0, null]));
        assert_eq!(v["continuation"]["residual"], Value::Null);
        assert_eq!(v["continuation"]["stalled"], json!(true));
        assert_eq!(v["march"]["steps"], json!(4));
        assert_eq!(v["march"]["steady_history"], json!([2.0, 0.5]));
        assert_eq!(v["march"]["iterations"], json!(7));
        assert_eq!(
            v["march"]["last"],
            json!({"kind": "singular", "reason": "no pivot"})
        );
    }
}
