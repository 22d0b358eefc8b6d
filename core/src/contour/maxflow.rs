//! Maximum flow / minimum s-t cut by Dinic's algorithm (blocking flows on BFS level graphs),
//! for the pick's graph cut (refine.rs). Written here rather than taken from a crate: the
//! `pathfinding` crate's Edmonds-Karp finds one augmenting path per breadth-first search, far
//! too slow for the ~10⁵ arcs of an image band, and no maintained max-flow crate without
//! std-incompatible dependencies was found for wasm32. Dinic's is short, deterministic (arcs
//! are visited in the order they were added) and, on the unit-distance grid graphs of image
//! segmentation, fast: a few tens of phases.
//!
//! Capacities are f64 ≥ 0; the depth-first search is iterative, so long augmenting paths
//! cannot overflow the stack (wasm's is small).

/// A directed graph with capacities, node 0 … n−1.
pub(crate) struct FlowGraph {
    /// Per node, its first arc in `next` order (usize::MAX for none).
    head: Vec<usize>,
    /// Per arc: target, residual capacity, the next arc of the same tail.
    to: Vec<usize>,
    cap: Vec<f64>,
    next: Vec<usize>,
}

const NONE: usize = usize::MAX;

impl FlowGraph {
    pub(crate) fn new(nodes: usize) -> FlowGraph {
        FlowGraph {
            head: vec![NONE; nodes],
            to: Vec::new(),
            cap: Vec::new(),
            next: Vec::new(),
        }
    }

    /// Add the arc a → b of capacity `ab` and its reverse b → a of capacity `ba` (0 for a
    /// one-way arc). Negative or NaN capacities count as 0.
    pub(crate) fn add(&mut self, a: usize, b: usize, ab: f64, ba: f64) {
        let clean = |c: f64| if c > 0.0 { c } else { 0.0 };
        for (from, to, c) in [(a, b, clean(ab)), (b, a, clean(ba))] {
            self.to.push(to);
            self.cap.push(c);
            self.next.push(self.head[from]);
            self.head[from] = self.to.len() - 1;
        }
    }

    /// Push the maximum flow from `s` to `t`; returns its value and, per node, whether it lies
    /// on the source side of a minimum cut (reachable from `s` in the residual graph).
    pub(crate) fn max_flow(&mut self, s: usize, t: usize) -> (f64, Vec<bool>) {
        let n = self.head.len();
        let mut total = 0.0;
        let mut level = vec![u32::MAX; n];
        let mut queue = Vec::with_capacity(n);
        // Capacities below this are treated as saturated, so rounding cannot loop forever.
        const EPS: f64 = 1e-9;
        loop {
            level.fill(u32::MAX);
            level[s] = 0;
            queue.clear();
            queue.push(s);
            let mut q = 0;
            while q < queue.len() {
                let u = queue[q];
                q += 1;
                let mut e = self.head[u];
                while e != NONE {
                    let v = self.to[e];
                    if self.cap[e] > EPS && level[v] == u32::MAX {
                        level[v] = level[u] + 1;
                        queue.push(v);
                    }
                    e = self.next[e];
                }
            }
            if level[t] == u32::MAX {
                let reach = level.iter().map(|&l| l != u32::MAX).collect();
                return (total, reach);
            }
            // Blocking flow: iterative DFS along level-increasing arcs with current-arc pointers.
            let mut current = self.head.clone();
            let mut path: Vec<usize> = Vec::new(); // arcs from s
            let mut u = s;
            loop {
                if u == t {
                    let push = path
                        .iter()
                        .map(|&e| self.cap[e])
                        .fold(f64::INFINITY, f64::min);
                    total += push;
                    let mut cut = path.len();
                    for (k, &e) in path.iter().enumerate() {
                        self.cap[e] -= push;
                        self.cap[e ^ 1] += push;
                        if self.cap[e] <= EPS && cut == path.len() {
                            cut = k;
                        }
                    }
                    // Resume from the tail of the first saturated arc.
                    path.truncate(cut);
                    u = path.last().map_or(s, |&e| self.to[e]);
                    continue;
                }
                let mut e = current[u];
                while e != NONE {
                    let v = self.to[e];
                    if self.cap[e] > EPS && level[v] == level[u] + 1 {
                        break;
                    }
                    e = self.next[e];
                }
                current[u] = e;
                if e != NONE {
                    path.push(e);
                    u = self.to[e];
                } else {
                    // Dead end: no more flow through u in this phase.
                    level[u] = u32::MAX;
                    match path.pop() {
                        Some(back) => {
                            u = self.to[back ^ 1];
                            current[u] = self.next[current[u]];
                        }
                        None => break,
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn max_flow_of_a_small_network() {
        // CLRS figure 26.1: maximum flow 23.
        let mut g = FlowGraph::new(6);
        for (a, b, c) in [
            (0, 1, 16.0),
            (0, 2, 13.0),
            (2, 1, 4.0),
            (1, 3, 12.0),
            (3, 2, 9.0),
            (2, 4, 14.0),
            (4, 3, 7.0),
            (3, 5, 20.0),
            (4, 5, 4.0),
        ] {
            g.add(a, b, c, 0.0);
        }
        let (flow, source_side) = g.max_flow(0, 5);
        assert!((flow - 23.0).abs() < 1e-9, "{flow}");
        // The minimum cut {s, v1, v2, v4} | {v3, t}: 12 + 7 + 4 = 23.
        assert_eq!(source_side, [true, true, true, false, true, false]);
    }

    #[test]
    fn cut_of_a_chain_is_at_its_weakest_link() {
        // s - 1 - 2 - 3 - t, two-way links; the weakest (0.5) is cut.
        let mut g = FlowGraph::new(5);
        g.add(0, 1, 10.0, 10.0);
        g.add(1, 2, 3.0, 3.0);
        g.add(2, 3, 0.5, 0.5);
        g.add(3, 4, 2.0, 2.0);
        g.add(0, 4, f64::NAN, -1.0);
        let (flow, side) = g.max_flow(0, 4);
        assert_eq!(flow, 0.5);
        assert_eq!(side, [true, true, true, false, false]);
    }
}
