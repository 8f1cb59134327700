//! Stages and the plan: the set of stages that the requested analyses need, each run
//! once, in dependency order. A scene that asks only for `texture` builds a surface and
//! its statistics, and nothing else.

use skid_spec::Analysis;

/// A unit of work whose result later stages share.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Stage {
    Surface,
    Texture,
    Material,
    Hysteresis,
    Wet,
    Fe,
    Hydroplaning,
    Ifi,
    /// The wet model on a rigid validation geometry (inclined pad, squeeze strip).
    Film,
    /// The FE core's block procedure: compression and shear between rigid plates.
    FeBlock,
}

impl Stage {
    pub fn name(self) -> &'static str {
        match self {
            Stage::Surface => "surface",
            Stage::Texture => "texture",
            Stage::Material => "material",
            Stage::Hysteresis => "hysteresis",
            Stage::Wet => "wet",
            Stage::Fe => "fe",
            Stage::Hydroplaning => "hydroplaning",
            Stage::Ifi => "ifi",
            Stage::Film => "film",
            Stage::FeBlock => "fe_block",
        }
    }

    /// Direct prerequisites. The enum order is a topological order of this graph.
    pub fn needs(self) -> &'static [Stage] {
        match self {
            Stage::Surface | Stage::Material | Stage::Film => &[],
            Stage::Texture => &[Stage::Surface],
            Stage::Hysteresis => &[Stage::Texture, Stage::Material],
            // the spring-bed tire has no rubber law: the film needs only the pavement
            Stage::Wet => &[Stage::Surface],
            Stage::Fe => &[Stage::Surface, Stage::Material],
            // Gallaway and PAVDRN take the texture depth (ETD from the MPD).
            Stage::Hydroplaning => &[Stage::Texture],
            // IFI needs a friction: the hysteresis model's (moist) or the wet model's.
            Stage::Ifi => &[Stage::Texture],
            Stage::FeBlock => &[Stage::Material],
        }
    }

    /// The stage that produces an analysis.
    pub fn of(a: Analysis) -> Stage {
        match a {
            Analysis::Texture => Stage::Texture,
            Analysis::Hysteresis => Stage::Hysteresis,
            Analysis::Wet => Stage::Wet,
            Analysis::Fe => Stage::Fe,
            Analysis::Hydroplaning => Stage::Hydroplaning,
            Analysis::Ifi => Stage::Ifi,
        }
    }
}

/// The stage that produces an analysis for a scene: the wet analysis on a validation
/// geometry needs neither surface nor material.
pub fn stage_for(a: Analysis, scene: &skid_spec::Scene) -> Stage {
    match (a, scene.numerics.wet.geometry) {
        (Analysis::Wet, skid_spec::WetGeometry::Tire) => Stage::Wet,
        (Analysis::Wet, _) => Stage::Film,
        (Analysis::Fe, _) if scene.numerics.fe.procedure == skid_spec::FeProcedure::Block => {
            Stage::FeBlock
        }
        (a, _) => Stage::of(a),
    }
}

/// The stages a scene needs, in execution order, each once.
pub fn plan_scene(scene: &skid_spec::Scene) -> Vec<Stage> {
    plan_stages(
        scene
            .analyses
            .iter()
            .map(|&a| stage_for(a, scene))
            .collect(),
    )
}

/// The stages needed for `analyses`, in execution order, each once.
pub fn plan(analyses: &[Analysis]) -> Vec<Stage> {
    plan_stages(analyses.iter().map(|&a| Stage::of(a)).collect())
}

fn plan_stages(mut todo: Vec<Stage>) -> Vec<Stage> {
    let mut set = std::collections::BTreeSet::new();
    while let Some(s) = todo.pop() {
        if set.insert(s) {
            todo.extend_from_slice(s.needs());
        }
    }
    set.into_iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_only_needs_surface() {
        assert_eq!(
            plan(&[Analysis::Texture]),
            vec![Stage::Surface, Stage::Texture]
        );
    }

    #[test]
    fn order_respects_needs() {
        let p = plan(&[Analysis::Wet, Analysis::Hydroplaning, Analysis::Hysteresis]);
        for (i, s) in p.iter().enumerate() {
            for n in s.needs() {
                assert!(p[..i].contains(n), "{s:?} before {n:?}");
            }
        }
    }
}
