//! Connected components of the object pixels and the choice of one of them.
//!
//! Object pixels are 8-connected (so the background is 4-connected, and the components are
//! exactly the regions whose boundaries trace.rs follows). Labelling is the classic two-pass
//! union-find (Rosenfeld & Pfaltz), with the smaller label kept as root so that a component's
//! root was created at its first pixel in raster order.
//!
//! Holes do not count: a component is the region inside its outer boundary. "Largest" compares
//! the areas enclosed by the outer boundaries, and a point inside a hole picks the component
//! around the hole.

use super::threshold::Binarized;
use super::trace::outer_boundary;
use crate::geometry::{contains, signed_area, Point};

/// Size and position of one component.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ComponentStats {
    /// Number of object pixels.
    pub pixels: u64,
    /// Row-major index of its first pixel in raster order (top row, then leftmost).
    pub first: usize,
    /// Bounding box of its pixels, inclusive.
    pub min_x: u32,
    /// See `min_x`.
    pub min_y: u32,
    /// See `min_x`.
    pub max_x: u32,
    /// See `min_x`.
    pub max_y: u32,
}

impl ComponentStats {
    /// An upper bound of the area enclosed by the component's traced boundary, in px²: the
    /// boundary stays within one pixel of the pixels' centres.
    fn area_bound(&self) -> f64 {
        f64::from(self.max_x - self.min_x + 2) * f64::from(self.max_y - self.min_y + 2)
    }
}

/// The labelled image: `labels[i]` is 0 on the background, k + 1 on component k.
#[derive(Clone, Debug)]
pub struct Components {
    /// One label per pixel, row-major.
    pub labels: Vec<u32>,
    /// One entry per component, in the raster order of their first pixels.
    pub stats: Vec<ComponentStats>,
    width: usize,
    height: usize,
}

/// Label the 8-connected components of the object pixels.
pub fn label(bin: &Binarized) -> Components {
    let (w, h) = (bin.width() as usize, bin.height() as usize);
    let mut labels = vec![0u32; w * h];
    // parent[0] is unused: label 0 is the background.
    let mut parent: Vec<u32> = vec![0];
    for y in 0..h {
        for x in 0..w {
            let i = y * w + x;
            if !bin.inside(i) {
                continue;
            }
            let north = if y > 0 { labels[i - w] } else { 0 };
            // With the north neighbour on the object, west, north-west and north-east are all
            // 8-adjacent to it and already share its set.
            let l = if north != 0 {
                north
            } else {
                let west = if x > 0 { labels[i - 1] } else { 0 };
                let nw = if x > 0 && y > 0 { labels[i - w - 1] } else { 0 };
                let ne = if x + 1 < w && y > 0 {
                    labels[i - w + 1]
                } else {
                    0
                };
                let mut l = 0;
                for n in [west, nw, ne] {
                    if n != 0 {
                        l = if l == 0 { n } else { union(&mut parent, l, n) };
                    }
                }
                if l == 0 {
                    l = parent.len() as u32;
                    parent.push(l);
                }
                l
            };
            labels[i] = l;
        }
    }
    // Roots are the smallest labels of their sets, so one increasing pass flattens the forest;
    // numbering roots in increasing order numbers components by their first pixel.
    let mut id = vec![0u32; parent.len()];
    let mut count = 0u32;
    for l in 1..parent.len() {
        let p = parent[parent[l] as usize];
        parent[l] = p;
        if p as usize == l {
            count += 1;
            id[l] = count;
        }
    }
    let mut stats: Vec<Option<ComponentStats>> = vec![None; count as usize];
    for (y, row) in labels.chunks_exact_mut(w).enumerate() {
        for (x, label) in row.iter_mut().enumerate() {
            if *label == 0 {
                continue;
            }
            let k = id[parent[*label as usize] as usize];
            *label = k;
            let (x, y) = (x as u32, y as u32);
            let s = stats[k as usize - 1].get_or_insert(ComponentStats {
                pixels: 0,
                first: y as usize * w + x as usize,
                min_x: x,
                min_y: y,
                max_x: x,
                max_y: y,
            });
            s.pixels += 1;
            s.min_x = s.min_x.min(x);
            s.max_x = s.max_x.max(x);
            s.max_y = y;
        }
    }
    Components {
        labels,
        stats: stats.into_iter().flatten().collect(),
        width: w,
        height: h,
    }
}

fn find(parent: &mut [u32], mut l: u32) -> u32 {
    while parent[l as usize] != l {
        let grand = parent[parent[l as usize] as usize];
        parent[l as usize] = grand;
        l = grand;
    }
    l
}

fn union(parent: &mut [u32], a: u32, b: u32) -> u32 {
    let (ra, rb) = (find(parent, a), find(parent, b));
    let (lo, hi) = (ra.min(rb), ra.max(rb));
    parent[hi as usize] = lo;
    lo
}

/// The component whose outer boundary encloses the largest area, with that boundary; `None`
/// when there is no object pixel. Ties go to the component met first in raster order.
pub fn largest(bin: &Binarized, comps: &Components) -> Option<(usize, Vec<Point>)> {
    // Tracing is cheap but not free: visit components by decreasing bounding box and stop once
    // no box can hold more than the best area found (noise specks are then never traced).
    let mut order: Vec<usize> = (0..comps.stats.len()).collect();
    order.sort_by(|&a, &b| {
        comps.stats[b]
            .area_bound()
            .total_cmp(&comps.stats[a].area_bound())
            .then(a.cmp(&b))
    });
    let mut best: Option<(usize, Vec<Point>, f64)> = None;
    for k in order {
        let bound = comps.stats[k].area_bound();
        if best.as_ref().is_some_and(|b| bound < b.2) {
            break;
        }
        let outline = outer_boundary(bin, comps.stats[k].first);
        let area = signed_area(&outline).abs();
        let better = match &best {
            None => true,
            Some((j, _, a)) => area > *a || (area == *a && k < *j),
        };
        if better {
            best = Some((k, outline, area));
        }
    }
    best.map(|(k, outline, _)| (k, outline))
}

/// Smallest share of the traced component's pixels at which another component counts as an
/// object left out: a letter beside the word's largest one, a second coin, but not
/// the specks that noise and JPEG artefacts leave around a threshold (the count is
/// [`crate::contour::Traced::others`]).
pub const OTHER_OBJECT_SHARE: f64 = 0.05;

/// How many components other than `chosen` (whose outer boundary is `outline`) hold at least
/// [`OTHER_OBJECT_SHARE`] of its pixels and lie outside that boundary: the objects the tracing
/// left out. One inside a hole of the chosen one (the dot of a ring) is within its outline,
/// which takes it in.
pub fn others(comps: &Components, chosen: usize, outline: &[Point]) -> usize {
    let least = OTHER_OBJECT_SHARE * comps.stats[chosen].pixels as f64;
    comps
        .stats
        .iter()
        .enumerate()
        .filter(|&(k, c)| k != chosen && c.pixels as f64 >= least)
        .filter(|(_, c)| {
            let (x, y) = (c.first % comps.width, c.first / comps.width);
            !contains(outline, Point::new(x as f64 + 0.5, y as f64 + 0.5))
        })
        .count()
}

/// Why no component was found under a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PickMiss {
    /// The point is not on the image.
    Outside,
    /// The point is on the background around the objects.
    Background,
}

/// The component under pixel (x, y): the one the pixel belongs to or, for a pixel in a hole,
/// the one around the hole.
pub fn at(comps: &Components, x: u32, y: u32) -> Result<usize, PickMiss> {
    let (w, h) = (comps.width, comps.height);
    let (x, y) = (x as usize, y as usize);
    if x >= w || y >= h {
        return Err(PickMiss::Outside);
    }
    let start = y * w + x;
    if comps.labels[start] != 0 {
        return Ok(comps.labels[start] as usize - 1);
    }
    // Flood the 4-connected background region of the point. If it reaches the image border it
    // is the outer background; otherwise it is a hole, and the pixel above its first pixel in
    // raster order belongs to the component around it (that pixel lies on a row above the
    // whole hole, so a component inside the hole cannot hold it).
    let mut seen = vec![false; comps.labels.len()];
    let mut stack = vec![start];
    seen[start] = true;
    let mut first = start;
    while let Some(i) = stack.pop() {
        let (px, py) = (i % w, i / w);
        if px == 0 || py == 0 || px + 1 == w || py + 1 == h {
            return Err(PickMiss::Background);
        }
        first = first.min(i);
        for n in [i - 1, i + 1, i - w, i + w] {
            if comps.labels[n] == 0 && !seen[n] {
                seen[n] = true;
                stack.push(n);
            }
        }
    }
    match comps.labels[first - w] {
        0 => Err(PickMiss::Background),
        l => Ok(l as usize - 1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contour::grey::GreyField;

    fn field(rows: &[&str]) -> GreyField {
        let data = rows
            .iter()
            .flat_map(|r| r.chars().map(|c| if c == '#' { 255.0 } else { 0.0 }))
            .collect();
        GreyField {
            width: rows[0].len() as u32,
            height: rows.len() as u32,
            data,
        }
    }

    const PICTURE: [&str; 9] = [
        "#.........",
        ".#..#####.",
        "....#...#.",
        ".##.#.#.#.",
        ".#..#...#.",
        "....#####.",
        "..........",
        "#.##......",
        "#..#......",
    ];

    #[test]
    fn labels_eight_connected_components() {
        let f = field(&PICTURE);
        let bin = Binarized::new(&f, 127, false);
        let c = label(&bin);
        // The diagonal pair top-left, the ring, the island in it, the L at (1..2, 3..4), the
        // bar at the bottom left, and the hook at the bottom.
        assert_eq!(c.stats.len(), 6);
        let lab = |x: usize, y: usize| c.labels[y * 10 + x];
        assert_eq!(lab(0, 0), lab(1, 1));
        assert_eq!(lab(4, 1), lab(8, 5));
        assert_ne!(lab(6, 3), lab(4, 3));
        assert_eq!(lab(1, 3), lab(1, 4));
        assert_eq!(lab(0, 7), lab(0, 8));
        assert_eq!(lab(2, 7), lab(3, 8));
        // Numbered by first pixel in raster order, with exact sizes and boxes.
        assert_eq!(c.stats[0].first, 0);
        assert_eq!(c.stats[0].pixels, 2);
        let ring = c.stats[(lab(4, 1) - 1) as usize];
        assert_eq!(ring.pixels, 16);
        assert_eq!(
            (ring.min_x, ring.min_y, ring.max_x, ring.max_y),
            (4, 1, 8, 5)
        );
        let total: u64 = c.stats.iter().map(|s| s.pixels).sum();
        let object = f.data.iter().filter(|&&g| g > 127.5).count() as u64;
        assert_eq!(total, object);
    }

    #[test]
    fn label_agrees_with_flood_fill() {
        // A pseudo-random pattern: every pair of 8-adjacent object pixels shares a label, and
        // the number of components equals that found by flood filling.
        let (w, h) = (37usize, 23usize);
        let mut state = 12345u32;
        let data: Vec<f32> = (0..w * h)
            .map(|_| {
                state = state.wrapping_mul(1_103_515_245).wrapping_add(12345);
                if (state >> 16) % 100 < 45 {
                    255.0
                } else {
                    0.0
                }
            })
            .collect();
        let f = GreyField {
            width: w as u32,
            height: h as u32,
            data,
        };
        let bin = Binarized::new(&f, 127, false);
        let c = label(&bin);
        let mut seen = vec![false; w * h];
        let mut floods = 0;
        for s in 0..w * h {
            if !bin.inside(s) || seen[s] {
                continue;
            }
            floods += 1;
            let mut stack = vec![s];
            seen[s] = true;
            while let Some(i) = stack.pop() {
                let (x, y) = ((i % w) as i64, (i / w) as i64);
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let (nx, ny) = (x + dx, y + dy);
                        if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                            continue;
                        }
                        let n = (ny as usize) * w + nx as usize;
                        if bin.inside(n) {
                            assert_eq!(c.labels[n], c.labels[i]);
                            if !seen[n] {
                                seen[n] = true;
                                stack.push(n);
                            }
                        }
                    }
                }
            }
        }
        assert_eq!(c.stats.len(), floods);
        assert!(floods > 10);
    }

    #[test]
    fn largest_counts_the_area_inside_the_outline() {
        // The ring has fewer pixels than the solid block but encloses more.
        let f = field(&[
            "..........",
            ".#######..",
            ".#.....#..",
            ".#.....#..",
            ".#.....#..",
            ".#######..",
            "..........",
            "#####.....",
            "#####.....",
            "#####.....",
            "#####.....",
            "#####.....",
        ]);
        let bin = Binarized::new(&f, 127, false);
        let c = label(&bin);
        assert!(c.stats[0].pixels < c.stats[1].pixels);
        let (k, outline) = largest(&bin, &c).unwrap();
        assert_eq!(k, 0);
        assert!(signed_area(&outline).abs() > 30.0);
    }

    #[test]
    fn pick_under_a_point() {
        let f = field(&PICTURE);
        let bin = Binarized::new(&f, 127, false);
        let c = label(&bin);
        let ring = (c.labels[14] - 1) as usize;
        let island = (c.labels[3 * 10 + 6] - 1) as usize;
        assert_eq!(at(&c, 4, 1), Ok(ring));
        assert_eq!(at(&c, 6, 3), Ok(island));
        // Inside the hole, around the island: the ring.
        assert_eq!(at(&c, 5, 2), Ok(ring));
        assert_eq!(at(&c, 7, 4), Ok(ring));
        assert_eq!(at(&c, 9, 8), Err(PickMiss::Background));
        assert_eq!(at(&c, 2, 4), Err(PickMiss::Background));
        assert_eq!(at(&c, 10, 0), Err(PickMiss::Outside));
    }
}
