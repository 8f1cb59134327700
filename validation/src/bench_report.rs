//! `skid bench-report`: criterion's saved estimates (`target/criterion/<bench>/new/
//! estimates.json`) as the table of docs/performance.md, with each bench's target and the
//! machine it ran on. The table sits between `<!-- bench-report:start -->` and
//! `<!-- bench-report:end -->`; prose around it is kept.

use std::fmt::Write as _;
use std::path::Path;

use crate::error::RunError;

/// Targets from the issues, by criterion bench id (its directory name).
pub const TARGETS: &[(&str, &str, &str)] = &[
    (
        "fe_footprint_lwst_300",
        "FE: tire footprint, 300 × (5 + 2) Q4 ring sector, inflated and loaded (24 psi, 1085 lbf over 80 mm), 20 steps",
        "— (no target; feeds pressure: fe)",
    ),
    (
        "fe_sliding_2d_full_one_speed",
        "FE: 2-D periodic sliding run, 20 elements and 80 steps per pitch, 10 pitches, one speed",
        "< 30 s (#7)",
    ),
    (
        "fe_sliding_2d_full_one_speed_coulomb",
        "FE: the same run with Coulomb friction μ_c = 0.3 at the contact (unsymmetric tangent, sparse LU)",
        "— (no target)",
    ),
    (
        "texture_analyse_100m_profile_200k_points",
        "MPD + HDC + moments + fit of a 100 m profile at 0.5 mm",
        "< 50 ms (#3)",
    ),
    (
        "surface_self_affine_1024x1024",
        "2-D self-affine synthesis, 1024²",
        "< 100 ms (#3)",
    ),
    (
        "hysteresis_point_rel_tol_1e-10",
        "one μ_H(v) point (frequency integral + GW inversion)",
        "< 20 µs (#4)",
    ),
    (
        "hysteresis_point_rel_tol_1e-8",
        "one μ_H(v) point at rel. tol 1e-8",
        "work–precision",
    ),
    (
        "hysteresis_point_rel_tol_1e-4",
        "one μ_H(v) point at rel. tol 1e-4",
        "work–precision",
    ),
    (
        "hysteresis_curve_100_speeds_100_elements_random",
        "100 speeds × 100-element random patch",
        "< 50 ms (#4)",
    ),
    (
        "wet_tire_steady_48x48",
        "coupled tire film, steady smooth, 30 mph, 49² nodes, linear-gap faces (sequenced from 25²: the direct solve from the interpolated film fails within its budget — 25 iterations, 30 since session 25 — and the pseudo-transient march from it finishes, session 14)",
        "part of the 50 ms on 101² (#5)",
    ),
    (
        "wet_tire_steady_100x100",
        "coupled tire film, steady smooth, 30 mph, 101² nodes, linear-gap faces (sequenced 26² → 51² → 101²: 51² by the march after its direct solve fails, 101² by the direct solve, session 14; its 27 iterations within the budget of 30 since session 25)",
        "< 50 ms (#5)",
    ),
    (
        "wet_tire_steady_turbulent_48x48",
        "the 49² steady film with the turbulent-film correction (Hirs/Blasius, water.turbulence: {})",
        "— (cost of the option)",
    ),
    (
        "wet_tire_transient_rough_24x24",
        "coupled tire film, rough transient, 45 mph, 25² nodes × 48 steps over 1 mm rms with a 20 mm correlation length (test_problems::rough_power_balance; conforming starts and the stall exit, session 17)",
        "101² × 1500 steps < 2 s (#5)",
    ),
    (
        "wet_tire_newton_iteration_40x40",
        "one Newton iteration of a rough time step, 41² nodes (test_problems::rough_step: 30 mph, 0.5 mm rms correlated pavement, the third step from its conformed start; assembly, condensed LU — the checked multifrontal LU since session 25 —, line search, re-assembly; session 23)",
        "unit cost of the transient (#5: ≈ 12 per step at 40²)",
    ),
    (
        "wet_tire_newton_iteration_100x100",
        "one Newton iteration of a rough time step, 101² nodes (the problem of the 41² row, test_problems::rough_step; session 23)",
        "unit cost of the 101² × 1500 target (#5: ≈ 52 per step; one per step would already be ≈ 30 s)",
    ),
    (
        "wet_film_lu_faer_40x40",
        "numeric factorisation of one condensed Newton matrix of the 41² rough step (3 362 unknowns) by faer's partial-pivoting sparse LU (COLAMD, analysis reused; skid's choice until session 24)",
        "— (the comparison behind sparse::checked_lu)",
    ),
    (
        "wet_film_lu_multifrontal_40x40",
        "the same matrix by skid's multifrontal LU with restricted pivoting (AMD on A + Aᵀ, analysis reused; sparse::symmetric_lu, session 25)",
        "— (the comparison behind sparse::checked_lu)",
    ),
    (
        "wet_film_lu_faer_100x100",
        "numeric factorisation of one condensed Newton matrix of the 101² rough step (20 402 unknowns) by faer's partial-pivoting sparse LU",
        "— (the comparison behind sparse::checked_lu)",
    ),
    (
        "wet_film_lu_multifrontal_100x100",
        "the same matrix by skid's multifrontal LU with restricted pivoting (sparse::symmetric_lu, session 25)",
        "— (the comparison behind sparse::checked_lu)",
    ),
    (
        "wet_pad_steady_100x100",
        "Reynolds assembly + sparse Cholesky + solve, 101² nodes",
        "linear core of the 50 ms tire target (#5)",
    ),
    (
        "fe_newton_iteration_3d_40x40x10",
        "FE: one Newton iteration, 40×40×10 H8 block (45 387 equations)",
        "< 1 s (#6)",
    ),
    (
        "fe_assembly_3d_40x40x10",
        "FE: tangent + residual assembly, 3-D block",
        "part of the 1 s (#6)",
    ),
    (
        "fe_factorize_3d_40x40x10",
        "FE: sparse Cholesky (symbolic reused), 3-D block",
        "part of the 1 s (#6)",
    ),
    (
        "fe_solve_3d_40x40x10",
        "FE: triangular solves, 3-D block",
        "part of the 1 s (#6)",
    ),
    (
        "fe_newton_iteration_2d_400x40",
        "FE: one Newton iteration, 400×40 Q4 strip (31 278 equations)",
        "< 0.1 s (#6)",
    ),
    (
        "fe_assembly_2d_400x40",
        "FE: tangent + residual assembly, 2-D strip",
        "part of the 0.1 s (#6)",
    ),
    (
        "fe_factorize_2d_400x40",
        "FE: sparse Cholesky, 2-D strip",
        "part of the 0.1 s (#6)",
    ),
    (
        "fe_solve_2d_400x40",
        "FE: triangular solves, 2-D strip",
        "part of the 0.1 s (#6)",
    ),
];

fn format_ns(ns: f64) -> String {
    if ns < 1e3 {
        format!("{ns:.0} ns")
    } else if ns < 1e6 {
        format!("{:.2} µs", ns / 1e3)
    } else if ns < 1e9 {
        format!("{:.2} ms", ns / 1e6)
    } else {
        format!("{:.2} s", ns / 1e9)
    }
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!("{cpu}, {cores} cores")
}

/// The Markdown table for the benches found under `criterion_dir`.
pub fn table(criterion_dir: &Path) -> Result<String, RunError> {
    let mut rows = Vec::new();
    let rd = std::fs::read_dir(criterion_dir).map_err(RunError::io(criterion_dir))?;
    let mut ids: Vec<String> = rd
        .flatten()
        .filter(|e| e.path().join("new/estimates.json").is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    ids.sort();
    for id in ids {
        let p = criterion_dir.join(&id).join("new/estimates.json");
        let text = std::fs::read_to_string(&p).map_err(RunError::io(&p))?;
        let v: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| RunError::Golden(format!("{}: {e}", p.display())))?;
        let med = v["median"]["point_estimate"]
            .as_f64()
            .ok_or_else(|| RunError::Golden(format!("{}: no median", p.display())))?;
        let lo = v["median"]["confidence_interval"]["lower_bound"]
            .as_f64()
            .unwrap_or(med);
        let hi = v["median"]["confidence_interval"]["upper_bound"]
            .as_f64()
            .unwrap_or(med);
        let (what, target) = TARGETS
            .iter()
            .find(|t| t.0 == id)
            .map(|t| (t.1, t.2))
            .unwrap_or(("", "—"));
        rows.push(format!(
            "| `{id}` | {what} | {target} | {} ({}–{}) |",
            format_ns(med),
            format_ns(lo),
            format_ns(hi)
        ));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Machine: {}. Median and 95 % interval of criterion's estimate.\n",
        machine()
    );
    s.push_str(
        "| bench | what | target | measured median (95 % CI) |\n| --- | --- | --- | --- |\n",
    );
    for r in rows {
        s.push_str(&r);
        s.push('\n');
    }
    Ok(s)
}

/// The bench id of a table row (`| \`id\` | …`), `None` for any other line.
fn row_id(line: &str) -> Option<&str> {
    line.strip_prefix("| `")?.split('`').next()
}

/// Marks a row carried over from the previous report.
const CARRIED: &str = " †";

/// Replace the marked block of `doc` with `table`, keeping the rows of benches that `table`
/// has no estimate for — a partial run (`cargo bench --bench wet`, or a fresh `target/`)
/// must not drop the others. Such rows are marked † (once) and sorted in with the fresh
/// ones, and a line under the table says that they were not re-measured.
pub fn splice(doc: &str, table: &str) -> Result<String, RunError> {
    let (start, end) = ("<!-- bench-report:start -->", "<!-- bench-report:end -->");
    let (Some(i), Some(j)) = (doc.find(start), doc.find(end)) else {
        return Err(RunError::Golden(format!(
            "the document has no `{start}` … `{end}` block"
        )));
    };
    let fresh: Vec<&str> = table.lines().filter(|l| row_id(l).is_some()).collect();
    let carried: Vec<String> = doc[i + start.len()..j]
        .lines()
        .filter(|l| row_id(l).is_some_and(|id| fresh.iter().all(|f| row_id(f) != Some(id))))
        .map(|l| {
            if l.ends_with(&format!("{CARRIED} |")) {
                l.to_owned()
            } else {
                format!(
                    "{}{CARRIED} |",
                    l.trim_end().trim_end_matches('|').trim_end()
                )
            }
        })
        .collect();
    let mut rows: Vec<&str> = fresh
        .iter()
        .copied()
        .chain(carried.iter().map(|s| s.as_str()))
        .collect();
    rows.sort_by_key(|l| row_id(l));
    let mut out = String::new();
    let mut placed = false;
    for line in table.lines() {
        if row_id(line).is_some() {
            if !placed {
                for r in &rows {
                    out.push_str(r);
                    out.push('\n');
                }
                placed = true;
            }
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    if !placed {
        for r in &rows {
            out.push_str(r);
            out.push('\n');
        }
    }
    if !carried.is_empty() {
        out.push_str(
            "\n† not re-measured by the run that wrote this table: carried from the previous \
             report (its date and machine are in the text above the table).\n",
        );
    }
    Ok(format!("{}{start}\n{out}{}", &doc[..i], &doc[j..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_estimates_and_splices() {
        let dir = tempfile::tempdir().unwrap();
        let b = dir.path().join("hysteresis_point_rel_tol_1e-10/new");
        std::fs::create_dir_all(&b).unwrap();
        std::fs::write(b.join("estimates.json"), r#"{"median":{"point_estimate":2880.0,"confidence_interval":{"lower_bound":2800.0,"upper_bound":2950.0}}}"#).unwrap();
        let t = table(dir.path()).unwrap();
        assert!(t.contains("| `hysteresis_point_rel_tol_1e-10` | one μ_H(v) point (frequency integral + GW inversion) | < 20 µs (#4) | 2.88 µs (2.80 µs–2.95 µs) |"), "{t}");
        let doc = "a\n<!-- bench-report:start -->\nold\n<!-- bench-report:end -->\nb\n";
        let out = splice(doc, &t).unwrap();
        assert!(
            out.starts_with("a\n<!-- bench-report:start -->\nMachine:")
                && out.ends_with("<!-- bench-report:end -->\nb\n")
        );
        assert!(splice("no markers", &t).is_err());
    }

    /// A partial run keeps the rows it did not measure, marked † once, sorted in by id; a
    /// re-measured row replaces the old one and loses its mark.
    #[test]
    fn splice_keeps_rows_it_did_not_measure() {
        let doc = "<!-- bench-report:start -->\nMachine: old.\n\n| bench | what | target | measured median (95 % CI) |\n| --- | --- | --- | --- |\n| `a_old` | x | — | 1 ms (1 ms–1 ms) |\n| `m_both` | y | — | 5 ms (5 ms–5 ms) † |\n<!-- bench-report:end -->\n";
        let table = "Machine: new.\n\n| bench | what | target | measured median (95 % CI) |\n| --- | --- | --- | --- |\n| `m_both` | y | — | 4 ms (4 ms–4 ms) |\n| `z_new` | z | — | 2 ms (2 ms–2 ms) |\n";
        let out = splice(doc, table).unwrap();
        let rows: Vec<&str> = out.lines().filter(|l| row_id(l).is_some()).collect();
        assert_eq!(
            rows,
            [
                "| `a_old` | x | — | 1 ms (1 ms–1 ms) † |",
                "| `m_both` | y | — | 4 ms (4 ms–4 ms) |",
                "| `z_new` | z | — | 2 ms (2 ms–2 ms) |",
            ]
        );
        assert!(out.contains("Machine: new.") && out.contains("† not re-measured"));
        // spliced again, nothing changes (the mark is not doubled)
        assert_eq!(splice(&out, table).unwrap(), out);
        // a full run leaves no mark and no note
        let full = "Machine: new.\n\n| bench | what | target | measured median (95 % CI) |\n| --- | --- | --- | --- |\n| `a_old` | x | — | 1 ms (1 ms–1 ms) |\n| `m_both` | y | — | 4 ms (4 ms–4 ms) |\n| `z_new` | z | — | 2 ms (2 ms–2 ms) |\n";
        let clean = splice(&out, full).unwrap();
        assert!(!clean.contains('†'), "{clean}");
    }
}
