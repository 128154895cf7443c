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
//! Both can record a step trace for teaching ([`TraceEvent`]).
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

use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Which rule set a label.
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

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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
    pub source: Option<u32>,
    /// `f64::INFINITY` when the node was never reached.
    pub cost: f64,
    pub mode: LabelMode,
}

/// One step of a search, for stepping through it in the app (0-based node indices).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TraceEvent {
    /// The modified search starts sweep `sweep` (1-based).
    Sweep { sweep: u32 },
    /// The modified search switches to reverse mode at node `at` (after c_at < c_at−1),
    /// or runs its closing complete reverse pass (`at` = last node).
    Reverse { at: u32 },
    /// Dijkstra settles `node` at `cost` (its label is final).
    Settle { node: u32, cost: f64 },
    /// Edge `from → to` examined: `old` cost of `to` (∞ if none), candidate `new` cost.
    Relax {
        from: u32,
        to: u32,
        old: f64,
        new: f64,
    },
    /// `node`'s label changed to [source, cost], set by `mode`.
    Label {
        node: u32,
        source: u32,
        cost: f64,
        mode: LabelMode,
    },
}

/// What a search found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SearchResult {
    pub labels: Vec<Label>,
    /// D1 … Dk as node indices; empty when the goal is unreachable.
    pub path_nodes: Vec<u32>,
    /// Path length (∞ when unreachable).
    pub length: f64,
    /// Sweeps of the modified search (Dijkstra: 1).
    pub sweeps: u32,
    pub trace: Vec<TraceEvent>,
}

impl SearchResult {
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

fn finish(labels: Vec<Label>, sweeps: u32, trace: Vec<TraceEvent>) -> SearchResult {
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
/// asking `neighbours(u, out)` for a node's neighbours only when it is expanded (the
/// on-demand visibility graph of [`crate::stages::visibility::LazyGraph`]). `neighbours`
/// returns false to give up (the caller's work budget ran out): then `None`.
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
/// let r = astar(&nodes, |u, out| { out.extend_from_slice(adj[u]); true }).unwrap();
/// assert_eq!(r.path_nodes, vec![0, 3]);
/// assert_eq!(r.length, 1.0);
/// ```
pub fn astar(
    nodes: &[crate::geom::Point],
    mut neighbours: impl FnMut(usize, &mut Vec<u32>) -> bool,
) -> Option<SearchResult> {
    let k = nodes.len();
    let mut labels = initial_labels(k);
    if k == 0 {
        return Some(finish(labels, 1, Vec::new()));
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
    while let Some(HeapItem(_, u)) = heap.pop() {
        let u = u as usize;
        let c = labels[u].cost;
        if c >= expanded_at[u] {
            continue;
        }
        expanded_at[u] = c;
        if u == k - 1 {
            break;
        }
        if !neighbours(u, &mut out) {
            return None;
        }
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
    }
    Some(finish(labels, 1, Vec::new()))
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

/// Dijkstra from node 0 to node k − 1 with a binary heap; `trace` records the steps.
pub fn dijkstra(k: usize, edges: &[[u32; 2]], lengths: &[f64], trace: bool) -> SearchResult {
    let adj = Adjacency::new(k, edges, lengths);
    let mut labels = initial_labels(k);
    let mut events = Vec::new();
    if k == 0 {
        return finish(labels, 1, events);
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
                        source: u as u32,
                        cost: new,
                        mode: LabelMode::Dijkstra,
                    });
                }
                heap.push(HeapItem(new, v as u32));
            }
        }
    }
    finish(labels, 1, events)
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
        return finish(labels, 0, events);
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
                    source: from as u32,
                    cost: new,
                    mode,
                });
            }
            true
        } else {
            false
        }
    };
    // Reverse mode at node i: p = i−1 … 1 from q in p+1 ..= i.
    let reverse = |labels: &mut Vec<Label>, events: &mut Vec<TraceEvent>, i: usize| -> bool {
        if trace {
            events.push(TraceEvent::Reverse { at: i as u32 });
        }
        let mut changed = false;
        for p in (1..i).rev() {
            for (q, l) in adj.of(p) {
                if q > p && q <= i {
                    changed |= relax(labels, events, q, p, l, LabelMode::Reverse);
                }
            }
        }
        changed
    };
    loop {
        sweeps += 1;
        if trace {
            events.push(TraceEvent::Sweep { sweep: sweeps });
        }
        let mut changed = false;
        for i in 1..k {
            for (j, l) in adj.of(i) {
                if j < i {
                    changed |= relax(&mut labels, &mut events, j, i, l, LabelMode::Forward);
                }
            }
            if i >= 2 && labels[i].cost < labels[i - 1].cost {
                changed |= reverse(&mut labels, &mut events, i);
            }
        }
        changed |= reverse(&mut labels, &mut events, k - 1);
        // k sweeps always suffice (Bellman–Ford bound); the guard only protects against NaN.
        if !changed || sweeps as usize > k + 1 {
            break;
        }
    }
    finish(labels, sweeps, events)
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
        assert!(m.trace.contains(&TraceEvent::Reverse { at: 2 }));
        assert_eq!(m.sweeps, 2); // the second sweep confirms nothing changes
        let d = dijkstra(4, &edges, &lengths, true);
        assert_eq!(d.length, 2.0);
        assert!(matches!(d.trace[0], TraceEvent::Settle { node: 0, .. }));
    }
}
