//! The plan's JSON, as the CLI prints it and `plan_json` returns it (derived
//! `Serialize` views; numbers as the shortest text that reads back equal).

use super::{Plan, PlanTimings};
use crate::num::Num;
use serde::Serialize;
use serde_json::value::RawValue;

/// What the plan JSON carries beside the plan itself (all optional).
#[derive(Debug, Default, Clone, Copy)]
pub struct PlanJsonExtras<'a> {
    /// The stage timings: a `"timing_ms"` member.
    pub timings: Option<&'a PlanTimings>,
    /// Why there is no path, as its JSON ([`crate::why::Why::to_json`]): a `"why"` member.
    /// Raw JSON, so that planning does not depend on the diagnosis that reads it
    /// ([`crate::why::plan_json`] fills it).
    pub why: Option<&'a RawValue>,
}

impl Plan {
    /// The CLI's JSON:
    /// `{"reachable":…,"reason":…,"length":L|null,"path":[[x,y],…],"nodes":k,
    /// "visible_edges":e,"forbidden_edges":f,"sweeps":s,"graph":"query"|"full"|"mesh","expanded":x}`
    /// where `visible_edges` counts the graph's edges (the query's: those of the `expanded`
    /// nodes' passes) and `forbidden_edges` the examined segments the forbidden-path test
    /// rejected (the exact build examines only segments tangent at both ends, the paper's
    /// every pair). With smoothing a `"smooth":{"length":…,"arcs":n,"infeasible":[…]}`
    /// member follows; with no path and [`crate::why::plan_json`] a `"why":{…}` member;
    /// with an end a map's simplified wall covered, `"nudged":{"start":[x,y],"goal":[x,y]}`
    /// (either key alone; see [`Plan::nudged`]; pixel-area frame, y down).
    pub fn to_json(&self) -> String {
        self.to_json_with(PlanJsonExtras::default())
    }

    /// [`Plan::to_json`] with the extras: `"timing_ms":{"total":…,"obstacles":…,
    /// "visibility":…,"search":…}` and the `"why"` member.
    pub fn to_json_with(&self, extras: PlanJsonExtras) -> String {
        let t = extras.timings;
        let view = PlanJson {
            reachable: self.reachable,
            reason: self.reason.as_deref(),
            length: Num(self.length),
            path: self.path.iter().map(|p| [Num(p.x), Num(p.y)]).collect(),
            nodes: self.nodes.len(),
            visible_edges: self.visible.len(),
            forbidden_edges: self.forbidden,
            sweeps: self.sweeps,
            graph: self.graph.name(),
            expanded: self.expanded,
            smooth: self.smoothed.as_ref().map(|s| SmoothJson {
                length: Num(s.length),
                arcs: s.arcs.len(),
                infeasible: self.smooth_reasons.iter().map(String::as_str).collect(),
            }),
            why: extras.why,
            nudged: (self.nudged != [None, None]).then(|| NudgedJson {
                start: self.nudged[0].map(|p| [Num(p.x), Num(p.y)]),
                goal: self.nudged[1].map(|p| [Num(p.x), Num(p.y)]),
            }),
            timing_ms: t.map(|t| TimingJson {
                total: Num(t.total),
                obstacles: Num(t.obstacles),
                visibility: Num(t.visibility),
                search: Num(t.search),
            }),
        };
        // Plain structs of bools, numbers and strings: serialising cannot fail.
        serde_json::to_string(&view).unwrap_or_default()
    }
}

/// The CLI's plan JSON (see [`Plan::to_json`]); fields serialise in this order.
#[derive(Serialize)]
struct PlanJson<'a> {
    reachable: bool,
    reason: Option<&'a str>,
    length: Num,
    path: Vec<[Num; 2]>,
    nodes: usize,
    visible_edges: usize,
    forbidden_edges: usize,
    sweeps: u32,
    graph: &'static str,
    expanded: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    smooth: Option<SmoothJson<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    why: Option<&'a RawValue>,
    #[serde(skip_serializing_if = "Option::is_none")]
    nudged: Option<NudgedJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    timing_ms: Option<TimingJson>,
}

#[derive(Serialize)]
struct SmoothJson<'a> {
    length: Num,
    arcs: usize,
    infeasible: Vec<&'a str>,
}

/// Where a covered end was planned from (see `Plan::nudged`).
#[derive(Serialize)]
struct NudgedJson {
    #[serde(skip_serializing_if = "Option::is_none")]
    start: Option<[Num; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    goal: Option<[Num; 2]>,
}

#[derive(Serialize)]
struct TimingJson {
    total: Num,
    obstacles: Num,
    visibility: Num,
    search: Num,
}
