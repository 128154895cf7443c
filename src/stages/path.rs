//! Stage 9: shortest path — Dijkstra and the paper's modified Dijkstra (paper section
//! "Modified Dijkstra's algorithm", Figure 9).
//!
//! Both compute node labels L(i) = [source, cost] from D1 (cost c1 = 0) and follow the
//! sources back from Dk. [`dijkstra`] uses a binary heap. [`modified_dijkstra`] is the
//! paper's two-mode search: in *forward* mode node i takes the best of c_j + d_ji over
//! the lower-numbered nodes j < i; whenever a node's cost drops below its predecessor's
//! (c_i < c_{i−1}, the paper's "much smaller"), *reverse* mode re-evaluates the earlier
//! nodes p = i−1 … 2 from the later ones (c̄_p = min over q in p+1..i of c_q + d_qp) and keeps
//! the better label. A sweep is one forward pass plus a complete reverse pass; sweeps
//! repeat until no label changes, so the labels satisfy every edge in both directions
//! and equal Dijkstra's distances on every graph (positive lengths).
//!
//! Both can record a step trace for teaching ([`TraceEvent`]): every label the search
//! sets, every edge it tries, the modified search's mode switches and, at the end, the
//! path read back from Dk through the sources. The app narrates exactly these events.
//!
//! ```
//! use turnpath::stages::path::{dijkstra, modified_dijkstra};
//! // 0 —1— 1 —1— 2, and a long direct edge 0 —5— 2.
//! let edges = [[0, 1], [1, 2], [0, 2]];
//! let lengths = [1.0, 1.0, 5.0];
//! let d = dijkstra(3, &edges, &lengths, false);
//! assert_eq!((d.path_nodes.clone(), d.length), (vec![0, 1, 2], 2.0));
//! assert_eq!(modified_dijkstra(3, &edges, &lengths, false).length, 2.0);
//! ```

use serde::Serialize;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Which search runs on the graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SearchMethod {
    /// Dijkstra with a binary heap (default).
    #[default]
    Dijkstra,
    /// The paper's forward/reverse modified Dijkstra, iterated until stable.
    Modified,
}

impl SearchMethod {
    /// The JSON name: `"dijkstra"` or `"modified"`.
    pub fn name(self) -> &'static str {
        match self {
            SearchMethod::Dijkstra => "dijkstra",
            SearchMethod::Modified => "modified",
        }
    }

    /// Read `"dijkstra"` or `"modified"`.
    pub fn parse(s: &str) -> Option<SearchMethod> {
        match s {
            "dijkstra" => Some(SearchMethod::Dijkstra),
            "modified" => Some(SearchMethod::Modified),
            _ => None,
        }
    }
}

/// Which rule set a label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LabelMode {
    /// D1 itself (c1 = 0).
    Start,
    /// The modified search's forward mode (from a lower-numbered node).
    Forward,
    /// The modified search's reverse mode (from a higher-numbered node).
    Reverse,
    /// Plain Dijkstra.
    Dijkstra,
}

impl LabelMode {
    /// The JSON name, lower case.
    pub fn name(self) -> &'static str {
        match self {
            LabelMode::Start => "start",
            LabelMode::Forward => "forward",
            LabelMode::Reverse => "reverse",
            LabelMode::Dijkstra => "dijkstra",
        }
    }
}

/// A node label L(i) = [source, cost] and the mode that set it (0-based indices here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Label {
    /// The node the cost comes through (none for D1 or an unreached node).
    pub source: Option<u32>,
    /// `f64::INFINITY` when the node was never reached.
    pub cost: f64,
    /// The rule that set the label.
    pub mode: LabelMode,
}

/// One step of a search, for stepping through it in the app. Node indices are 0-based;
/// costs are path lengths in map units (∞, which JSON cannot spell, serialises as `null`).
/// Serialised with its kind in `"event"`, e.g. `{"event":"relax","from":0,"to":2,…}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "event", rename_all = "lowercase")]
pub enum TraceEvent {
    /// The modified search starts sweep `sweep` (1-based): forward mode from D2.
    Sweep {
        /// The sweep's number, from 1.
        sweep: u32,
    },
    /// The modified search switches to reverse mode at node `at`: after c_at < c_at−1
    /// (`closing` false), or for the complete reverse pass that closes a sweep (`closing`
    /// true, `at` = last node).
    Reverse {
        /// The node where reverse mode starts.
        at: u32,
        /// Whether this is the reverse pass that closes the sweep.
        closing: bool,
    },
    /// The modified search returns to forward mode at `at` after a reverse pass.
    Forward {
        /// The node where forward mode resumes.
        at: u32,
    },
    /// The modified search evaluates `node` in `mode`: it tries every way into it from
    /// the earlier nodes (forward) or from the later ones up to the switch (reverse).
    Evaluate {
        /// The node evaluated.
        node: u32,
        /// Forward or reverse.
        mode: LabelMode,
    },
    /// Dijkstra settles `node` at `cost` (its label is final).
    Settle {
        /// The node settled.
        node: u32,
        /// Its final cost.
        cost: f64,
    },
    /// Edge `from → to` tried in `mode`: `old` cost of `to` (∞ if none), candidate `new`
    /// cost; `better` when `new < old` (the label changes next).
    Relax {
        /// The node the edge leaves.
        from: u32,
        /// The node the edge reaches.
        to: u32,
        /// `to`'s cost before (∞ if none).
        old: f64,
        /// The candidate cost through `from`.
        new: f64,
        /// Whether `new < old`.
        better: bool,
        /// The rule tried.
        mode: LabelMode,
    },
    /// `node`'s label changed from cost `old` to [source, cost], set by `mode` (D1's
    /// start label has no source).
    Label {
        /// The relabelled node.
        node: u32,
        /// The node it is reached from (none for D1).
        source: Option<u32>,
        /// The new cost.
        cost: f64,
        /// The cost before.
        old: f64,
        /// The rule that set it.
        mode: LabelMode,
    },
    /// Reading the path back: L(node) names `source`, reached at `cost`.
    Back {
        /// The node read.
        node: u32,
        /// The node its label names.
        source: u32,
        /// Its cost.
        cost: f64,
    },
    /// The search is over: the path D1 … Dk (empty when the goal has no label) and its length.
    Path {
        /// D1 … Dk as node indices (empty when unreachable).
        nodes: Vec<u32>,
        /// The path length (∞ when unreachable).
        length: f64,
    },
}

/// What a search found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SearchResult {
    /// Each node's label L(i) after the search.
    pub labels: Vec<Label>,
    /// D1 … Dk as node indices; empty when the goal is unreachable.
    pub path_nodes: Vec<u32>,
    /// Path length (∞ when unreachable).
    pub length: f64,
    /// Sweeps of the modified search (Dijkstra: 1).
    pub sweeps: u32,
    /// The steps, when tracing was asked for.
    pub trace: Vec<TraceEvent>,
}

impl SearchResult {
    /// Whether a path was found.
    pub fn reachable(&self) -> bool {
        !self.path_nodes.is_empty()
    }
}

/// Compressed adjacency lists.
struct Adjacency {
    start: Vec<u32>,
    to: Vec<u32>,
    len: Vec<f64>,
}

impl Adjacency {
    fn new(k: usize, edges: &[[u32; 2]], lengths: &[f64]) -> Adjacency {
        let mut deg = vec![0u32; k + 1];
        for e in edges {
            deg[e[0] as usize] += 1;
            deg[e[1] as usize] += 1;
        }
        let mut start = vec![0u32; k + 1];
        for i in 0..k {
            start[i + 1] = start[i] + deg[i];
        }
        let mut fill = start.clone();
        let m = start[k] as usize;
        let (mut to, mut len) = (vec![0u32; m], vec![0f64; m]);
        for (e, &l) in edges.iter().zip(lengths) {
            for (a, b) in [(e[0], e[1]), (e[1], e[0])] {
                let s = fill[a as usize] as usize;
                to[s] = b;
                len[s] = l;
                fill[a as usize] += 1;
            }
        }
        Adjacency { start, to, len }
    }

    #[inline]
    fn of(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let (s, e) = (self.start[i] as usize, self.start[i + 1] as usize);
        self.to[s..e]
            .iter()
            .zip(&self.len[s..e])
            .map(|(&t, &l)| (t as usize, l))
    }
}

#[derive(PartialEq)]
struct HeapItem(f64, u32);
impl Eq for HeapItem {}
impl PartialOrd for HeapItem {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for HeapItem {
    fn cmp(&self, other: &Self) -> Ordering {
        // Min-heap on cost, then on node for determinism.
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

/// The result from the final labels; with `tracing`, the read-back steps close the trace.
fn finish(
    labels: Vec<Label>,
    sweeps: u32,
    mut trace: Vec<TraceEvent>,
    tracing: bool,
) -> SearchResult {
    let k = labels.len();
    let mut path = Vec::new();
    let length = labels.last().map_or(f64::INFINITY, |l| l.cost);
    if k > 0 && length.is_finite() {
        let mut v = k - 1;
        path.push(v as u32);
        while let Some(s) = labels[v].source {
            v = s as usize;
            path.push(v as u32);
            if path.len() > k {
                debug_assert!(false, "label cycle");
                path.clear();
                break;
            }
        }
        path.reverse();
        if path.first() != Some(&0) {
            path.clear();
        }
    }
    if tracing {
        for w in path.windows(2).rev() {
            trace.push(TraceEvent::Back {
                node: w[1],
                source: w[0],
                cost: labels[w[1] as usize].cost,
            });
        }
        trace.push(TraceEvent::Path {
            nodes: path.clone(),
            length: if path.is_empty() {
                f64::INFINITY
            } else {
                length
            },
        });
    }
    SearchResult {
        labels,
        path_nodes: path,
        length: if length.is_finite() {
            length
        } else {
            f64::INFINITY
        },
        sweeps,
        trace,
    }
}

/// A* from node 0 to node k − 1 (k = `nodes.len()`) with the straight-line heuristic,
/// asking `neighbours(u, from, out)` for a node's neighbours only when it is expanded (the
/// on-demand visibility graph of [`crate::stages::visibility::LazyGraph`]); `from` is the
/// node u's cost comes through (`None` for the start), so the graph may leave out the
/// successors no shortest path through u takes (the taut rule). `neighbours` returns
/// false to give up (the caller's work budget ran out): then `None`.
///
/// The heuristic is consistent, so the length equals Dijkstra's on the same graph; a
/// node whose cost still drops after it was expanded (float rounding in the heuristic)
/// is expanded again, so rounding never costs optimality. Labels are Dijkstra's (mode
/// `Dijkstra`); nodes never reached keep cost ∞.
///
/// ```
/// use turnpath::geom::pt;
/// use turnpath::stages::path::astar;
/// // A square's corners: 0 → 3 the long way round, the diagonal 0–2 is missing.
/// let nodes = [pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
/// let adj: [&[u32]; 4] = [&[1, 3], &[0, 2], &[1, 3], &[0, 2]];
/// let r = astar(&nodes, |u, _from, out| { out.extend_from_slice(adj[u]); true }).unwrap();
/// assert_eq!(r.path_nodes, vec![0, 3]);
/// assert_eq!(r.length, 1.0);
/// ```
pub fn astar(
    nodes: &[crate::geom::Point],
    mut neighbours: impl FnMut(usize, Option<usize>, &mut Vec<u32>) -> bool,
) -> Option<SearchResult> {
    astar_partial(nodes, |u, ask, out| {
        neighbours(u, ask.from, out).then_some(f64::INFINITY)
    })
}

/// What [`astar_partial`] asks of a node's expansion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Expand {
    /// The node u's cost comes through (`None` for the start).
    pub from: Option<usize>,
    /// The successors due now: those v with |uv| + h(v) up to this (h: the straight line
    /// to the goal); the others may wait.
    pub slack: f64,
    /// A later part of the same expansion (the successors given before are not given
    /// again; at least one more is due).
    pub resume: bool,
}

/// A* as [`astar`], with expansions in parts (partial expansion): `successors(u, ask,
/// out)` gives u's successors v with |uv| + h(v) ≤ `ask.slack` (it may give more) and
/// returns the least |uv| + h(v) of those it has not given (∞ when none is left), or
/// `None` to give up. The search comes back to u (`resume`) when its key g(u) + that
/// value is the least in the queue, so every successor is in the queue before any node
/// of a higher key is expanded: the same length as expanding u whole, while the costly
/// successors of nodes far off the best path (their visibility tests) are never asked.
pub fn astar_partial(
    nodes: &[crate::geom::Point],
    mut successors: impl FnMut(usize, Expand, &mut Vec<u32>) -> Option<f64>,
) -> Option<SearchResult> {
    // A resumed expansion's heap entry: the node with this bit set.
    const RESUME: u32 = 1 << 31;
    let k = nodes.len();
    let mut labels = initial_labels(k);
    if k == 0 {
        return Some(finish(labels, 1, Vec::new(), false));
    }
    for l in labels.iter_mut().skip(1) {
        l.mode = LabelMode::Dijkstra;
    }
    let goal = nodes[k - 1];
    let h = |v: usize| (nodes[v] - goal).norm();
    let mut expanded_at = vec![f64::INFINITY; k];
    let mut heap = BinaryHeap::new();
    let mut out = Vec::new();
    heap.push(HeapItem(h(0), 0));
    while let Some(HeapItem(key, item)) = heap.pop() {
        let (u, resume) = ((item & !RESUME) as usize, item & RESUME != 0);
        let c = labels[u].cost;
        if resume {
            // A part of an expansion that a cheaper one has replaced.
            if c != expanded_at[u] {
                continue;
            }
        } else {
            if c >= expanded_at[u] {
                continue;
            }
            expanded_at[u] = c;
            if u == k - 1 {
                break;
            }
        }
        // Due now: every successor whose key is at most the next entry's (or u's own,
        // with none: the start's first part gives those on its straight line to the goal,
        // and the rest come as their keys are reached).
        let bound = heap.peek().map_or(key, |e| e.0).max(key);
        let ask = Expand {
            from: labels[u].source.map(|s| s as usize),
            slack: bound - c,
            resume,
        };
        let rest = successors(u, ask, &mut out)?;
        for &v in &out {
            let v = v as usize;
            let new = c + (nodes[v] - nodes[u]).norm();
            if new < labels[v].cost {
                labels[v] = Label {
                    source: Some(u as u32),
                    cost: new,
                    mode: LabelMode::Dijkstra,
                };
                heap.push(HeapItem(new + h(v), v as u32));
            }
        }
        if rest.is_finite() {
            heap.push(HeapItem(c + rest, u as u32 | RESUME));
        }
    }
    Some(finish(labels, 1, Vec::new(), false))
}

fn initial_labels(k: usize) -> Vec<Label> {
    let mut labels = vec![
        Label {
            source: None,
            cost: f64::INFINITY,
            mode: LabelMode::Forward
        };
        k
    ];
    if let Some(l) = labels.first_mut() {
        *l = Label {
            source: None,
            cost: 0.0,
            mode: LabelMode::Start,
        };
    }
    labels
}

/// D1's label c1 = 0, the first event of every trace.
fn start_event() -> TraceEvent {
    TraceEvent::Label {
        node: 0,
        source: None,
        cost: 0.0,
        old: f64::INFINITY,
        mode: LabelMode::Start,
    }
}

/// Dijkstra from node 0 to node k − 1 with a binary heap; `trace` records the steps.
pub fn dijkstra(k: usize, edges: &[[u32; 2]], lengths: &[f64], trace: bool) -> SearchResult {
    let adj = Adjacency::new(k, edges, lengths);
    let mut labels = initial_labels(k);
    let mut events = Vec::new();
    if k == 0 {
        return finish(labels, 1, events, trace);
    }
    if trace {
        events.push(start_event());
    }
    let mut done = vec![false; k];
    let mut heap = BinaryHeap::new();
    heap.push(HeapItem(0.0, 0));
    while let Some(HeapItem(c, u)) = heap.pop() {
        let u = u as usize;
        if done[u] || c > labels[u].cost {
            continue;
        }
        done[u] = true;
        if trace {
            events.push(TraceEvent::Settle {
                node: u as u32,
                cost: c,
            });
        }
        if u == k - 1 {
            break;
        }
        for (v, l) in adj.of(u) {
            if done[v] {
                continue;
            }
            let new = c + l;
            let old = labels[v].cost;
            if trace {
                events.push(TraceEvent::Relax {
                    from: u as u32,
                    to: v as u32,
                    old,
                    new,
                    better: new < old,
                    mode: LabelMode::Dijkstra,
                });
            }
            if new < old {
                labels[v] = Label {
                    source: Some(u as u32),
                    cost: new,
                    mode: LabelMode::Dijkstra,
                };
                if trace {
                    events.push(TraceEvent::Label {
                        node: v as u32,
                        source: Some(u as u32),
                        cost: new,
                        old,
                        mode: LabelMode::Dijkstra,
                    });
                }
                heap.push(HeapItem(new, v as u32));
            }
        }
    }
    finish(labels, 1, events, trace)
}

/// The paper's modified Dijkstra (see the module doc), iterated until no label changes.
pub fn modified_dijkstra(
    k: usize,
    edges: &[[u32; 2]],
    lengths: &[f64],
    trace: bool,
) -> SearchResult {
    let adj = Adjacency::new(k, edges, lengths);
    let mut labels = initial_labels(k);
    let mut events = Vec::new();
    let mut sweeps = 0u32;
    if k == 0 {
        return finish(labels, 0, events, trace);
    }
    let relax = |labels: &mut Vec<Label>,
                 events: &mut Vec<TraceEvent>,
                 from: usize,
                 to: usize,
                 l: f64,
                 mode: LabelMode|
     -> bool {
        let new = labels[from].cost + l;
        let old = labels[to].cost;
        if !new.is_finite() {
            return false;
        }
        if trace {
            events.push(TraceEvent::Relax {
                from: from as u32,
                to: to as u32,
                old,
                new,
                better: new < old,
                mode,
            });
        }
        if new < old {
            labels[to] = Label {
                source: Some(from as u32),
                cost: new,
                mode,
            };
            if trace {
                events.push(TraceEvent::Label {
                    node: to as u32,
                    source: Some(from as u32),
                    cost: new,
                    old,
                    mode,
                });
            }
            true
        } else {
            false
        }
    };
    // Reverse mode at node i: p = i−1 … 1 from q in p+1 ..= i.
    let reverse =
        |labels: &mut Vec<Label>, events: &mut Vec<TraceEvent>, i: usize, closing: bool| -> bool {
            if trace {
                events.push(TraceEvent::Reverse {
                    at: i as u32,
                    closing,
                });
            }
            let mut changed = false;
            for p in (1..i).rev() {
                if trace {
                    events.push(TraceEvent::Evaluate {
                        node: p as u32,
                        mode: LabelMode::Reverse,
                    });
                }
                for (q, l) in adj.of(p) {
                    if q > p && q <= i {
                        changed |= relax(labels, events, q, p, l, LabelMode::Reverse);
                    }
                }
            }
            changed
        };
    if trace {
        events.push(start_event());
    }
    loop {
        sweeps += 1;
        if trace {
            events.push(TraceEvent::Sweep { sweep: sweeps });
        }
        let mut changed = false;
        for i in 1..k {
            if trace {
                events.push(TraceEvent::Evaluate {
                    node: i as u32,
                    mode: LabelMode::Forward,
                });
            }
            for (j, l) in adj.of(i) {
                if j < i {
                    changed |= relax(&mut labels, &mut events, j, i, l, LabelMode::Forward);
                }
            }
            if i >= 2 && labels[i].cost < labels[i - 1].cost {
                changed |= reverse(&mut labels, &mut events, i, false);
                if trace && i + 1 < k {
                    events.push(TraceEvent::Forward { at: i as u32 + 1 });
                }
            }
        }
        changed |= reverse(&mut labels, &mut events, k - 1, true);
        // k sweeps always suffice (Bellman–Ford bound); the guard only protects against NaN.
        if !changed || sweeps as usize > k + 1 {
            break;
        }
    }
    finish(labels, sweeps, events, trace)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn unreachable_goal() {
        let r = dijkstra(3, &[[0, 1]], &[1.0], true);
        assert!(!r.reachable() && r.length.is_infinite());
        let m = modified_dijkstra(3, &[[0, 1]], &[1.0], true);
        assert!(!m.reachable());
        assert_eq!(m.labels[1].cost, 1.0);
    }

    #[test]
    fn reverse_mode_fixes_a_label() {
        // 0 — 2 is short, 1 is only reachable through 2: forward mode cannot label 1
        // (its only neighbour is later), the reverse pass at node 2 does.
        let edges = [[0, 2], [1, 2], [2, 3]];
        let lengths = [1.0, 1.0, 1.0];
        let m = modified_dijkstra(4, &edges, &lengths, true);
        assert_eq!(
            m.labels[1],
            Label {
                source: Some(2),
                cost: 2.0,
                mode: LabelMode::Reverse
            }
        );
        assert_eq!(m.length, 2.0);
        assert!(m.trace.contains(&TraceEvent::Reverse {
            at: 2,
            closing: false
        }));
        assert_eq!(
            m.trace.last(),
            Some(&TraceEvent::Path {
                nodes: vec![0, 2, 3],
                length: 2.0
            })
        );
        assert_eq!(m.sweeps, 2); // the second sweep confirms nothing changes
        let d = dijkstra(4, &edges, &lengths, true);
        assert_eq!(d.length, 2.0);
        assert!(matches!(
            d.trace[0],
            TraceEvent::Label {
                node: 0,
                source: None,
                ..
            }
        ));
        assert!(matches!(d.trace[1], TraceEvent::Settle { node: 0, .. }));
        // The path is read back from the goal, one hop per event.
        let back: Vec<_> = d
            .trace
            .iter()
            .filter_map(|e| match e {
                TraceEvent::Back { node, source, .. } => Some((*node, *source)),
                _ => None,
            })
            .collect();
        assert_eq!(back, vec![(3, 2), (2, 0)]);
    }

    #[test]
    fn trace_serialises_with_its_kind_in_event() {
        let d = dijkstra(2, &[[0, 1]], &[1.5], true);
        let json = serde_json::to_string(&d.trace).unwrap();
        assert_eq!(
            json,
            r#"[{"event":"label","node":0,"source":null,"cost":0.0,"old":null,"mode":"start"},{"event":"settle","node":0,"cost":0.0},{"event":"relax","from":0,"to":1,"old":null,"new":1.5,"better":true,"mode":"dijkstra"},{"event":"label","node":1,"source":0,"cost":1.5,"old":null,"mode":"dijkstra"},{"event":"settle","node":1,"cost":1.5},{"event":"back","node":1,"source":0,"cost":1.5},{"event":"path","nodes":[0,1],"length":1.5}]"#
        );
    }
}
