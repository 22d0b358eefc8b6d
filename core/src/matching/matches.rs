//! A node correspondence between two shapes and its file format, physmorph-matches/1
//! (shared/cli.md): computed by a criterion on the affinity matrix or given by the user.

use super::MatchError;
use crate::contour::MAX_NODES;
use crate::error::one_line;
use serde::{Deserialize, Serialize};

/// The `format` tag of a matches file.
pub const MATCHES_FORMAT: &str = "physmorph-matches/1";

/// The `method` of matches that were given rather than computed.
pub const GIVEN: &str = "given";

/// Which node of shape A goes with which node of shape B.
///
/// Invariants (checked by every constructor): indices in range, no node in two pairs, pairs
/// sorted by the node of A, `unmatched_a` / `unmatched_b` the nodes of each shape in no pair.
/// Serialises to (and parses from) the physmorph-matches/1 JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(into = "MatchesFile", try_from = "MatchesFile")]
pub struct Matches {
    /// How the pairs were found: "mutual", "optimal", "ordered" or "given".
    pub method: String,
    /// (node of A, node of B), sorted by the node of A.
    pub pairs: Vec<(usize, usize)>,
    /// Affinity Z_ij (eq. 9, dimensionless) of each pair, in the order of `pairs`; empty when
    /// the pairs were given without costs.
    pub costs: Vec<f64>,
    /// Nodes of A in no pair, ascending.
    pub unmatched_a: Vec<usize>,
    /// Nodes of B in no pair, ascending.
    pub unmatched_b: Vec<usize>,
    /// The affinity matrix Z (m rows for A's nodes, n columns for B's), row-major, when it was
    /// computed and kept (the page shows it as a heat map).
    pub affinity: Option<Vec<Vec<f64>>>,
}

impl Matches {
    /// Matches given by the user for shapes of `m` and `n` nodes, validated: every index in
    /// range, no node used twice, at least 2 pairs (eq. 21 interpolates between matched nodes,
    /// and the similarity of method.md §8 needs two).
    pub fn given(pairs: Vec<(usize, usize)>, m: usize, n: usize) -> Result<Matches, MatchError> {
        Matches::build(GIVEN.to_string(), pairs, Vec::new(), m, n)
    }

    /// Matches found by a criterion, with a cost per pair. Pairs may come in any order.
    pub(crate) fn computed(
        method: &str,
        mut scored: Vec<(usize, usize, f64)>,
        m: usize,
        n: usize,
    ) -> Result<Matches, MatchError> {
        if scored.len() < 2 {
            return Err(MatchError::TooFewMatched {
                method: method.to_string(),
                pairs: scored.len(),
            });
        }
        scored.sort_by_key(|&(i, j, _)| (i, j));
        let pairs = scored.iter().map(|&(i, j, _)| (i, j)).collect();
        let costs = scored.iter().map(|&(_, _, c)| c).collect();
        Matches::build(method.to_string(), pairs, costs, m, n)
    }

    fn build(
        method: String,
        mut pairs: Vec<(usize, usize)>,
        mut costs: Vec<f64>,
        m: usize,
        n: usize,
    ) -> Result<Matches, MatchError> {
        if !costs.is_empty() && costs.len() != pairs.len() {
            return Err(MatchError::CostCount {
                costs: costs.len(),
                pairs: pairs.len(),
            });
        }
        if let Some(k) = costs.iter().position(|c| !c.is_finite()) {
            return Err(MatchError::NonFiniteCost(k));
        }
        let mut owner_a = vec![None; m];
        let mut owner_b = vec![None; n];
        for (k, &(i, j)) in pairs.iter().enumerate() {
            for (side, index, len, owner) in [('A', i, m, &mut owner_a), ('B', j, n, &mut owner_b)]
            {
                if index >= len {
                    return Err(MatchError::IndexOutOfRange {
                        pair: k,
                        side,
                        index,
                        nodes: len,
                    });
                }
                if let Some(first) = owner[index] {
                    return Err(MatchError::NodeUsedTwice {
                        side,
                        index,
                        first,
                        second: k,
                    });
                }
                owner[index] = Some(k);
            }
        }
        if pairs.len() < 2 {
            return Err(MatchError::TooFewPairs(pairs.len()));
        }
        if !costs.is_empty() {
            let mut order: Vec<usize> = (0..pairs.len()).collect();
            order.sort_by_key(|&k| pairs[k]);
            costs = order.iter().map(|&k| costs[k]).collect();
        }
        pairs.sort_unstable();
        let free = |owner: &[Option<usize>]| -> Vec<usize> {
            (0..owner.len()).filter(|&i| owner[i].is_none()).collect()
        };
        Ok(Matches {
            method,
            unmatched_a: free(&owner_a),
            unmatched_b: free(&owner_b),
            pairs,
            costs,
            affinity: None,
        })
    }

    /// Parses a physmorph-matches/1 file for shapes of `m` and `n` nodes and validates it as
    /// [`Matches::given`] does. Only `format` and `pairs` are required; `method` defaults to
    /// "given", `costs` are kept when there is one per pair, the unmatched lists are recomputed.
    pub fn from_json(text: &str, m: usize, n: usize) -> Result<Matches, MatchError> {
        let file: MatchesFile =
            serde_json::from_str(text).map_err(|e| MatchError::Json(one_line(&e.to_string())))?;
        file.check_format()?;
        Matches::build(
            file.method.unwrap_or_else(|| GIVEN.to_string()),
            file.pairs,
            file.costs.unwrap_or_default(),
            m,
            n,
        )
    }

    /// The physmorph-matches/1 JSON text, pretty-printed.
    pub fn to_json(&self) -> String {
        // Serialising plain numbers and strings into a String cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Number of matched pairs.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// True when there are no pairs (never for a validated value).
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// The partner in B of each node of A (`None` when unmatched), for shapes of `m` nodes.
    pub fn partners(&self, m: usize) -> Vec<Option<usize>> {
        let mut out = vec![None; m];
        for &(i, j) in &self.pairs {
            if i < m {
                out[i] = Some(j);
            }
        }
        out
    }
}

/// The physmorph-matches/1 JSON as written on disk.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MatchesFile {
    format: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    method: Option<String>,
    pairs: Vec<(usize, usize)>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    costs: Option<Vec<f64>>,
    #[serde(default)]
    unmatched_a: Vec<usize>,
    #[serde(default)]
    unmatched_b: Vec<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    affinity: Option<Vec<Vec<f64>>>,
}

impl MatchesFile {
    fn check_format(&self) -> Result<(), MatchError> {
        if self.format == MATCHES_FORMAT {
            Ok(())
        } else {
            Err(MatchError::Format(one_line(&self.format)))
        }
    }
}

impl From<Matches> for MatchesFile {
    fn from(m: Matches) -> MatchesFile {
        MatchesFile {
            format: MATCHES_FORMAT.to_string(),
            method: Some(m.method),
            pairs: m.pairs,
            costs: Some(m.costs),
            unmatched_a: m.unmatched_a,
            unmatched_b: m.unmatched_b,
            affinity: m.affinity,
        }
    }
}

impl TryFrom<MatchesFile> for Matches {
    type Error = MatchError;

    /// Without the node counts only what the file itself states can be checked: the node
    /// counts are taken as large enough for every index it mentions, up to the
    /// [`MAX_NODES`] a shape may have. Use [`Matches::from_json`] when the shapes are known.
    fn try_from(file: MatchesFile) -> Result<Matches, MatchError> {
        file.check_format()?;
        // Capped: an index near usize::MAX overflowed `x + 1` and sized the bookkeeping by it.
        let largest = |side: &mut dyn Iterator<Item = usize>| {
            side.max().map_or(0, |x| x.saturating_add(1).min(MAX_NODES))
        };
        let m = largest(
            &mut file
                .pairs
                .iter()
                .map(|p| p.0)
                .chain(file.unmatched_a.iter().copied()),
        );
        let n = largest(
            &mut file
                .pairs
                .iter()
                .map(|p| p.1)
                .chain(file.unmatched_b.iter().copied()),
        );
        let mut out = Matches::build(
            file.method.unwrap_or_else(|| GIVEN.to_string()),
            file.pairs,
            file.costs.unwrap_or_default(),
            m,
            n,
        )?;
        out.affinity = file.affinity;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn given_matches_are_validated() {
        let ok = Matches::given(vec![(3, 1), (0, 4)], 5, 6).unwrap();
        assert_eq!(ok.pairs, vec![(0, 4), (3, 1)]);
        assert_eq!(ok.unmatched_a, vec![1, 2, 4]);
        assert_eq!(ok.unmatched_b, vec![0, 2, 3, 5]);
        assert_eq!(ok.method, "given");
        assert_eq!(
            Matches::given(vec![(0, 1), (5, 2)], 5, 6),
            Err(MatchError::IndexOutOfRange {
                pair: 1,
                side: 'A',
                index: 5,
                nodes: 5
            })
        );
        assert_eq!(
            Matches::given(vec![(0, 1), (2, 1)], 5, 6),
            Err(MatchError::NodeUsedTwice {
                side: 'B',
                index: 1,
                first: 0,
                second: 1
            })
        );
        assert_eq!(
            Matches::given(vec![(0, 1)], 5, 6),
            Err(MatchError::TooFewPairs(1))
        );
        let message = Matches::given(vec![(0, 9), (1, 1)], 5, 6)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("node 9 of B") && message.contains('('),
            "{message}"
        );
        assert!(!message.contains('\n'));
    }

    #[test]
    fn json_round_trip_is_the_physmorph_matches_format() {
        let mut m = Matches::computed("mutual", vec![(2, 0, 0.5), (0, 2, 0.25)], 3, 3).unwrap();
        assert_eq!(m.pairs, vec![(0, 2), (2, 0)]);
        assert_eq!(m.costs, vec![0.25, 0.5]);
        m.affinity = Some(vec![vec![1.0; 3]; 3]);
        let value: serde_json::Value = serde_json::from_str(&m.to_json()).unwrap();
        assert_eq!(value["format"], MATCHES_FORMAT);
        assert_eq!(value["method"], "mutual");
        assert_eq!(value["pairs"], serde_json::json!([[0, 2], [2, 0]]));
        assert_eq!(value["unmatched_a"], serde_json::json!([1]));
        assert_eq!(value["unmatched_b"], serde_json::json!([1]));
        assert_eq!(value["affinity"][1][2], 1.0);
        let back: Matches = serde_json::from_value(value).unwrap();
        assert_eq!(back, m);
        let parsed = Matches::from_json(&m.to_json(), 3, 3).unwrap();
        assert_eq!(parsed.pairs, m.pairs);
        assert_eq!(parsed.costs, m.costs);
    }

    #[test]
    fn json_errors_say_what_is_wrong() {
        let minimal = r#"{"format": "physmorph-matches/1", "pairs": [[0, 1], [2, 3]]}"#;
        let m = Matches::from_json(minimal, 4, 4).unwrap();
        assert_eq!(m.method, "given");
        assert_eq!(m.unmatched_a, vec![1, 3]);
        let wrong_format = r#"{"format": "physmorph-shape/1", "pairs": []}"#;
        assert_eq!(
            Matches::from_json(wrong_format, 4, 4),
            Err(MatchError::Format("physmorph-shape/1".into()))
        );
        let broken = r#"{"format": "physmorph-matches/1", "pairs": [[0, 1], [2]]}"#;
        let e = Matches::from_json(broken, 4, 4).unwrap_err();
        assert!(matches!(e, MatchError::Json(_)));
        assert!(e.to_string().contains("line 1"), "{e}");
        let out_of_range = r#"{"format": "physmorph-matches/1", "pairs": [[0, 1], [2, 7]]}"#;
        assert!(matches!(
            Matches::from_json(out_of_range, 4, 4),
            Err(MatchError::IndexOutOfRange { index: 7, .. })
        ));
        let costs = r#"{"format": "physmorph-matches/1", "pairs": [[0, 1], [2, 3]], "costs": [1]}"#;
        assert_eq!(
            Matches::from_json(costs, 4, 4),
            Err(MatchError::CostCount { costs: 1, pairs: 2 })
        );
        let unknown = r#"{"format": "physmorph-matches/1", "pairs": [[0, 1], [2, 3]], "pears": 1}"#;
        assert!(Matches::from_json(unknown, 4, 4)
            .unwrap_err()
            .to_string()
            .contains("pears"));
    }

    #[test]
    fn a_newline_in_an_unknown_key_stays_escaped() {
        // Fuzz finding json_parse/crash-ef8bc10c: serde_json quotes the unknown key `10\⏎{`,
        // whose JSON escape is a real newline, and the message came out on two lines.
        let text = "{\"10\\\\\\n{\"\"0\t{\"0\r\r:\r\r\t&[0(%5\"\t\r\r\r\r:\r\"10\\\\\\n{\"\"0\t{\"0\r\r:\r\r\t";
        for e in [
            Matches::from_json(text, 40, 40).unwrap_err(),
            Matches::from_json("{\"format\": \"a\\nb\", \"pairs\": []}", 4, 4).unwrap_err(),
        ] {
            let m = e.to_string();
            assert!(!m.contains('\n') && m.ends_with(')'), "{m}");
            assert!(m.contains(r"\n"), "{m}");
        }
    }

    #[test]
    fn deserialising_huge_indices_is_an_error() {
        // Found by the bad-input catalogue: an index of u64::MAX overflowed when the node count
        // was taken as the largest index + 1, and one of 10^12 would have sized a 16 TB table.
        for index in [u64::MAX, 1_000_000_000_000] {
            let text =
                format!(r#"{{"format": "physmorph-matches/1", "pairs": [[0, 0], [{index}, 1]]}}"#);
            let e = serde_json::from_str::<Matches>(&text).unwrap_err();
            assert!(e.to_string().contains(&format!("node {index} of A")), "{e}");
        }
        let fine = r#"{"format": "physmorph-matches/1", "pairs": [[0, 0], [4999, 1]]}"#;
        assert_eq!(
            serde_json::from_str::<Matches>(fine).unwrap().pairs[1],
            (4999, 1)
        );
    }
}
