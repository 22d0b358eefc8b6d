//! Maximum flow / minimum s-t cut for the pick's graph cut (refine.rs), by the algorithm of
//! Boykov and Kolmogorov ("An experimental comparison of min-cut/max-flow algorithms for energy
//! minimization in vision", IEEE PAMI 26(9), 2004): two search trees, from the source and from
//! the sink, grown over residual arcs until they touch, the path augmented, and the orphans
//! the augmentation leaves re-adopted (with the paper's time-stamp and distance heuristics)
//! rather than the trees rebuilt. On image grids it is several times faster than Dinic's
//! blocking flows (first tried here: ~200 ms a cut of a 43 000-pixel band, against ~40).
//!
//! Written here rather than taken from a crate: the `pathfinding` crate's Edmonds-Karp finds
//! one augmenting path per breadth-first search, far too slow for the ~10⁵ arcs of an image
//! band, and no maintained max-flow crate without std-incompatible dependencies was found for
//! wasm32. Deterministic: arcs are scanned in the order they were added, queues are FIFO.
//!
//! Nodes are 0 … n−1; the source and sink are implicit, reached through each node's terminal
//! capacities ([`FlowGraph::terminal`]). Capacities are f64 (negative or NaN count as 0).

use std::collections::VecDeque;

const NONE: usize = usize::MAX;
/// Parent marks: the node hangs from its terminal, or has lost its parent arc.
const TERMINAL: usize = usize::MAX - 1;
const ORPHAN: usize = usize::MAX - 2;
/// Residual capacities at or below this are saturated, so rounding cannot loop.
const EPS: f64 = 1e-9;

/// A graph of nodes with two-way arcs and terminal capacities.
pub(crate) struct FlowGraph {
    head: Vec<usize>,
    /// Per arc (arc e's reverse is e ^ 1): target, residual capacity, the next arc of its tail.
    to: Vec<usize>,
    cap: Vec<f64>,
    next: Vec<usize>,
    /// Per node: residual capacity from the source (> 0) or to the sink (< 0).
    tr: Vec<f64>,
    /// Flow already pushed straight from the source through a node to the sink.
    flow: f64,
}

fn clean(c: f64) -> f64 {
    if c > 0.0 {
        c
    } else {
        0.0
    }
}

impl FlowGraph {
    pub(crate) fn new(nodes: usize) -> FlowGraph {
        FlowGraph {
            head: vec![NONE; nodes],
            to: Vec::new(),
            cap: Vec::new(),
            next: Vec::new(),
            tr: vec![0.0; nodes],
            flow: 0.0,
        }
    }

    /// Add the arc a → b of capacity `ab` and its reverse b → a of capacity `ba`.
    pub(crate) fn add(&mut self, a: usize, b: usize, ab: f64, ba: f64) {
        for (from, to, c) in [(a, b, clean(ab)), (b, a, clean(ba))] {
            self.to.push(to);
            self.cap.push(c);
            self.next.push(self.head[from]);
            self.head[from] = self.to.len() - 1;
        }
    }

    /// Add capacity `source` from the source to node p and `sink` from p to the sink.
    pub(crate) fn terminal(&mut self, p: usize, source: f64, sink: f64) {
        let (source, sink) = (clean(source), clean(sink));
        // The common part flows straight through p.
        let both = source.min(sink);
        self.flow += both;
        self.tr[p] += source - sink;
    }

    /// Push the maximum flow; returns its value and, per node, whether it lies on the source
    /// side of a minimum cut (reachable from the source in the residual graph).
    pub(crate) fn max_flow(&mut self) -> (f64, Vec<bool>) {
        let n = self.head.len();
        let mut parent = vec![NONE; n];
        let mut sink_tree = vec![false; n];
        let mut ts = vec![0u64; n];
        let mut dist = vec![0u32; n];
        let mut active: VecDeque<usize> = VecDeque::new();
        let mut is_active = vec![false; n];
        let mut orphans: VecDeque<usize> = VecDeque::new();
        let mut time = 0u64;
        for p in 0..n {
            if self.tr[p] != 0.0 {
                parent[p] = TERMINAL;
                sink_tree[p] = self.tr[p] < 0.0;
                dist[p] = 1;
                active.push_back(p);
                is_active[p] = true;
            }
        }
        // The residual capacity of arc e in the direction its tree grows (source tree: along
        // e; sink tree: along its reverse).
        loop {
            // Growth: the first active node's arcs, until the trees touch.
            let mut middle = None;
            while let Some(&i) = active.front() {
                if parent[i] == NONE {
                    active.pop_front();
                    is_active[i] = false;
                    continue;
                }
                let mut e = self.head[i];
                while e != NONE {
                    let along = if sink_tree[i] {
                        self.cap[e ^ 1]
                    } else {
                        self.cap[e]
                    };
                    if along > EPS {
                        let j = self.to[e];
                        if parent[j] == NONE {
                            sink_tree[j] = sink_tree[i];
                            parent[j] = e ^ 1;
                            ts[j] = ts[i];
                            dist[j] = dist[i] + 1;
                            if !is_active[j] {
                                active.push_back(j);
                                is_active[j] = true;
                            }
                        } else if sink_tree[j] != sink_tree[i] {
                            middle = Some(if sink_tree[i] { e ^ 1 } else { e });
                            break;
                        } else if ts[j] <= ts[i] && dist[j] > dist[i] {
                            // A shorter way to the terminal: hang j from i.
                            parent[j] = e ^ 1;
                            ts[j] = ts[i];
                            dist[j] = dist[i] + 1;
                        }
                    }
                    e = self.next[e];
                }
                if middle.is_some() {
                    break;
                }
                active.pop_front();
                is_active[i] = false;
            }
            let Some(m) = middle else {
                break;
            };
            time += 1;
            // Augment along source root → … → tail(m) → head(m) → … → sink root.
            let (u, v) = (self.to[m ^ 1], self.to[m]);
            let mut push = self.cap[m];
            let mut i = u;
            while parent[i] != TERMINAL {
                let a = parent[i];
                push = push.min(self.cap[a ^ 1]);
                i = self.to[a];
            }
            push = push.min(self.tr[i]);
            let mut i = v;
            while parent[i] != TERMINAL {
                let a = parent[i];
                push = push.min(self.cap[a]);
                i = self.to[a];
            }
            push = push.min(-self.tr[i]);
            self.cap[m] -= push;
            self.cap[m ^ 1] += push;
            let mut i = u;
            loop {
                let a = parent[i];
                if a == TERMINAL {
                    self.tr[i] -= push;
                    if self.tr[i] <= EPS {
                        parent[i] = ORPHAN;
                        orphans.push_back(i);
                    }
                    break;
                }
                self.cap[a ^ 1] -= push;
                self.cap[a] += push;
                if self.cap[a ^ 1] <= EPS {
                    parent[i] = ORPHAN;
                    orphans.push_back(i);
                }
                i = self.to[a];
            }
            let mut i = v;
            loop {
                let a = parent[i];
                if a == TERMINAL {
                    self.tr[i] += push;
                    if -self.tr[i] <= EPS {
                        parent[i] = ORPHAN;
                        orphans.push_back(i);
                    }
                    break;
                }
                self.cap[a] -= push;
                self.cap[a ^ 1] += push;
                if self.cap[a] <= EPS {
                    parent[i] = ORPHAN;
                    orphans.push_back(i);
                }
                i = self.to[a];
            }
            self.flow += push;
            // Adoption: each orphan finds a new parent in its tree whose own chain still
            // reaches the terminal (the shortest such), or is freed and orphans its children.
            while let Some(i) = orphans.pop_front() {
                let sink = sink_tree[i];
                let mut best = (u32::MAX, NONE);
                let mut e = self.head[i];
                while e != NONE {
                    let j = self.to[e];
                    // Into i along the tree's direction: j → i (source tree), i → j (sink).
                    let along = if sink { self.cap[e] } else { self.cap[e ^ 1] };
                    if along > EPS && parent[j] != NONE && sink_tree[j] == sink {
                        // Does j's chain reach the terminal, and how far?
                        let mut d = 0u32;
                        let mut k = j;
                        let reaches = loop {
                            if ts[k] == time {
                                d += dist[k];
                                break true;
                            }
                            let a = parent[k];
                            d += 1;
                            if a == TERMINAL {
                                ts[k] = time;
                                dist[k] = 1;
                                break true;
                            }
                            if a == ORPHAN {
                                break false;
                            }
                            k = self.to[a];
                        };
                        if reaches {
                            if d < best.0 {
                                best = (d, e);
                            }
                            // Mark the chain with its distances for the next searches.
                            let mut k = j;
                            while ts[k] != time {
                                ts[k] = time;
                                dist[k] = d;
                                d -= 1;
                                k = self.to[parent[k]];
                            }
                        }
                    }
                    e = self.next[e];
                }
                if best.1 != NONE {
                    parent[i] = best.1;
                    ts[i] = time;
                    dist[i] = best.0 + 1;
                    continue;
                }
                // Freed: its neighbours in the tree become active, its children orphans.
                let mut e = self.head[i];
                while e != NONE {
                    let j = self.to[e];
                    if parent[j] != NONE && sink_tree[j] == sink {
                        let along = if sink { self.cap[e] } else { self.cap[e ^ 1] };
                        if along > EPS && !is_active[j] {
                            active.push_back(j);
                            is_active[j] = true;
                        }
                        let pj = parent[j];
                        if pj != TERMINAL && pj != ORPHAN && self.to[pj] == i {
                            parent[j] = ORPHAN;
                            orphans.push_back(j);
                        }
                    }
                    e = self.next[e];
                }
                parent[i] = NONE;
            }
        }
        let side = (0..n).map(|p| parent[p] != NONE && !sink_tree[p]).collect();
        (self.flow, side)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn max_flow_of_a_small_network() {
        // CLRS figure 26.1 (s, v1 … v4, t), maximum flow 23; v1 … v4 are nodes 0 … 3.
        let mut g = FlowGraph::new(4);
        g.terminal(0, 16.0, 0.0);
        g.terminal(1, 13.0, 0.0);
        for (a, b, c) in [
            (1, 0, 4.0),
            (0, 2, 12.0),
            (2, 1, 9.0),
            (1, 3, 14.0),
            (3, 2, 7.0),
        ] {
            g.add(a, b, c, 0.0);
        }
        g.terminal(2, 0.0, 20.0);
        g.terminal(3, 0.0, 4.0);
        let (flow, source_side) = g.max_flow();
        assert!((flow - 23.0).abs() < 1e-9, "{flow}");
        // The minimum cut {s, v1, v2, v4} | {v3, t}: 12 + 7 + 4 = 23.
        assert_eq!(source_side, [true, true, false, true]);
    }

    /// Edmonds-Karp on an adjacency matrix (node 0 the source, n−1 the sink): the oracle.
    fn edmonds_karp(mut c: Vec<Vec<f64>>) -> f64 {
        let n = c.len();
        let mut total = 0.0;
        loop {
            let mut prev = vec![usize::MAX; n];
            prev[0] = 0;
            let mut queue = VecDeque::from([0]);
            while let Some(u) = queue.pop_front() {
                for v in 0..n {
                    if prev[v] == usize::MAX && c[u][v] > 1e-12 {
                        prev[v] = u;
                        queue.push_back(v);
                    }
                }
            }
            if prev[n - 1] == usize::MAX {
                return total;
            }
            let (mut push, mut v) = (f64::INFINITY, n - 1);
            while v != 0 {
                push = push.min(c[prev[v]][v]);
                v = prev[v];
            }
            let mut v = n - 1;
            while v != 0 {
                c[prev[v]][v] -= push;
                c[v][prev[v]] += push;
                v = prev[v];
            }
            total += push;
        }
    }

    #[test]
    fn max_flow_matches_edmonds_karp_on_random_grids() {
        // Grids of 6 × 5 nodes with random two-way links and terminal capacities (many
        // zero, so the trees must grow through free nodes and re-adopt orphans); the cut's
        // value, summed over its arcs, equals the flow (max-flow min-cut).
        let mut noise = crate::synth_photo::Noise(0x5eed);
        for _ in 0..200 {
            let (w, h) = (6, 5);
            let n = w * h;
            let mut g = FlowGraph::new(n);
            let mut c = vec![vec![0.0; n + 2]; n + 2];
            let mut integer = |scale: f64| (noise.uniform() * scale).floor();
            let mut terminals = vec![];
            for p in 0..n {
                let (s, t) = (integer(12.0) - 6.0, integer(12.0) - 6.0);
                g.terminal(p, s, t);
                c[0][p + 1] += clean(s);
                c[p + 1][n + 1] += clean(t);
                terminals.push((clean(s), clean(t)));
            }
            let mut links = vec![];
            for p in 0..n {
                let (x, y) = (p % w, p / w);
                for q in [(x + 1 < w).then(|| p + 1), (y + 1 < h).then(|| p + w)]
                    .into_iter()
                    .flatten()
                {
                    let (ab, ba) = (integer(8.0), integer(8.0));
                    g.add(p, q, ab, ba);
                    c[p + 1][q + 1] += ab;
                    c[q + 1][p + 1] += ba;
                    links.push((p, q, ab, ba));
                }
            }
            let expected = edmonds_karp(c);
            let (flow, side) = g.max_flow();
            assert!((flow - expected).abs() < 1e-9, "{flow} {expected}");
            let mut cut: f64 = terminals
                .iter()
                .zip(&side)
                .map(|(&(s, t), &on)| if on { t } else { s })
                .sum();
            for &(p, q, ab, ba) in &links {
                if side[p] && !side[q] {
                    cut += ab;
                }
                if side[q] && !side[p] {
                    cut += ba;
                }
            }
            assert!((cut - expected).abs() < 1e-9, "{cut} {expected}");
        }
    }
}
