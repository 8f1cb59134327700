//! End-to-end: whole scenes through the runner.

use super::{rel, Check};
use crate::runner::run_set;
use skid_solver::units::MPH;

/// Golden folder for checks: $SKID_GOLDEN_DIR, else the workspace's `golden/`.
fn golden_dir() -> std::path::PathBuf {
    std::env::var_os("SKID_GOLDEN_DIR")
        .map(Into::into)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../golden"))
}

fn scene_golden() -> Result<f64, String> {
    let name = "self-affine-texture";
    let files = crate::cli::golden_render(name).map_err(|e| e.to_string())?;
    crate::golden::compare_scene(&golden_dir().join(name), &files).map(|_| 0.0)
}

/// The default scene: surface generated from MTD 1.12 mm → ISO MPD → ETD (= MTD by
/// construction) → Gallaway at 24 psi and 6.5 mm water; the hand value is 43.37 mph.
fn default_scene_gallaway() -> Result<f64, String> {
    let mut set = skid_spec::scenes::canonical(skid_spec::scenes::DEFAULT_SCENE)
        .ok_or("no default scene")?
        .map_err(|e| e.to_string())?;
    // the check needs the texture and hydroplaning stages only, not the wet tire film
    for p in &mut set.points {
        p.analyses.retain(|a| *a != skid_spec::Analysis::Wet);
    }
    let r = run_set(&set).map_err(|e| e.to_string())?;
    let h = r[0].hydroplaning.as_ref().ok_or("no hydroplaning result")?;
    let g = h
        .iter()
        .find(|e| e.method.name() == "gallaway")
        .ok_or("no Gallaway estimate")?;
    Ok(rel(g.speed / MPH, 43.37))
}

pub(super) fn checks() -> Vec<Check> {
    vec![
        Check {
            id: "e2e.scene.self_affine_texture_golden",
            source: "golden/self-affine-texture (csvdiff-style)",
            tolerance: 0.0,
            justification: "error 0 = every column within its golden tolerance (golden.rs)",
            measure: scene_golden,
        },
        Check {
            id: "e2e.scene.default_gallaway_speed",
            source: "§3.7 scene → MPD → ETD → Gallaway 1979",
            tolerance: 5e-4,
            justification: "ETD equals the scene's MTD to round-off; hand value has 4 figures",
            measure: default_scene_gallaway,
        },
    ]
}
