//! Prints how well each matching criterion recovers known correspondences on synthetic pairs
//! (issue #4): the share of reported pairs within one node of the truth, and the share of A's
//! nodes matched.
//!
//! `cargo run -p physmorph --release --example match_quality [pairs] [seed] [sigma-factor]
//! [sizes]`, sizes as `m:n,m:n` (default `60:60,48:60`).

use physmorph::fem::{Model, ModelParams, Sigma};
use physmorph::matching::{self, criteria, MatchParams, Method, ModalShape};
use physmorph::modal::Modes;
use physmorph::synth::{self, PairSpec, Severity};
use physmorph::Error;

const METHODS: [Method; 5] = Method::ALL;

fn main() {
    let mut args = std::env::args().skip(1);
    let count: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(20);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(2024);
    let model = match args.next().and_then(|s| s.parse().ok()) {
        Some(f) => ModelParams {
            sigma: Sigma::Factor(f),
            ..ModelParams::default()
        },
        None => ModelParams::default(),
    };
    let sizes: Vec<(usize, usize)> = match args.next() {
        Some(list) => list
            .split(',')
            .filter_map(|p| {
                let (m, n) = p.split_once(':')?;
                Some((m.parse().ok()?, n.parse().ok()?))
            })
            .collect(),
        None => vec![(60, 60), (48, 60)],
    };
    println!(
        "{count} pairs, seed {seed}, sigma {:?}, default band; correct = within one node",
        model.sigma
    );
    println!(
        "{:<10} {:>5} {:>5}  {:<8} {:>9} {:>9} {:>9}",
        "severity", "m", "n", "method", "correct", "matched", "worst"
    );
    for severity in [Severity::Mild, Severity::Moderate] {
        for &(m, n) in &sizes {
            let spec = PairSpec {
                nodes_a: m,
                nodes_b: n,
                severity,
            };
            let pairs = synth::pairs(count, seed, &spec);
            let mut sums = [(0.0, 0.0, 1.0f64); METHODS.len()];
            for p in &pairs {
                let (pa, pb) = matching::common_sigma(&p.a, &p.b, &model);
                let solve = |s, m| Modes::of(&Model::build(s, m)?).map_err(Error::from);
                let modes = solve(&p.a, &pa).and_then(|ma| Ok((ma, solve(&p.b, &pb)?)));
                for (k, &method) in METHODS.iter().enumerate() {
                    let score = modes
                        .as_ref()
                        .map_err(|e| e.to_string())
                        .and_then(|(ma, mb)| {
                            let params = MatchParams {
                                method,
                                ..MatchParams::default()
                            };
                            let z = matching::modal_affinity(
                                ModalShape::new(&p.a, ma),
                                ModalShape::new(&p.b, mb),
                                &params,
                            )
                            .map_err(|e| e.to_string())?;
                            criteria::assign(&z, method, true).map_err(|e| e.to_string())
                        })
                        .map(|found| p.score(&found.pairs, 1));
                    match score {
                        Ok(s) => {
                            sums[k].0 += s.correct;
                            sums[k].1 += s.matched;
                            sums[k].2 = sums[k].2.min(s.correct);
                        }
                        Err(e) => {
                            println!("  pair failed: {e}");
                            sums[k].2 = 0.0;
                        }
                    }
                }
            }
            let k = pairs.len() as f64;
            for (method, (correct, matched, worst)) in METHODS.iter().zip(sums) {
                println!(
                    "{:<10} {:>5} {:>5}  {:<8} {:>8.1}% {:>8.1}% {:>8.1}%",
                    format!("{severity:?}").to_lowercase(),
                    m,
                    n,
                    method.name(),
                    100.0 * correct / k,
                    100.0 * matched / k,
                    100.0 * worst
                );
            }
        }
    }
}
