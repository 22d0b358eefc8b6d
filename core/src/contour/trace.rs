//! The sub-pixel outer boundary of one connected component: marching squares on the signed grey
//! field h of [`Binarized`], following the single iso-line h = 0 that separates the component
//! from the background around it.
//!
//! The grid's nodes are pixel centres: pixel (i, j) covers [i, i+1] × [j, j+1] and its value
//! sits at (i + ½, j + ½), as in tiny-skia and the image warper. Where a grid edge joins an
//! object pixel to a background one, the contour crosses it at the linear interpolation of h
//! (Lorensen & Cline's rule in 2-D). Outside the image, pixels count as background and the
//! crossing is put on the image's edge, so an object cut by the border follows the border.
//!
//! Saddle cells (two object pixels on one diagonal, background on the other) join the object
//! diagonal, which makes the traced curves exactly the boundaries of 8-connected components
//! (components.rs labels with 8-connectivity). Starting on the edge above the component's first
//! pixel in raster order, which faces the unbounded background, the walk follows the outer
//! boundary only: holes are separate iso-lines it never visits.

use super::threshold::Binarized;
use crate::geometry::Point;

const TOP: u8 = 0;
const RIGHT: u8 = 1;
const BOTTOM: u8 = 2;
const LEFT: u8 = 3;

/// The closed outer boundary of the component whose first pixel in raster order is at the
/// row-major index `first`, as a polyline in pixels (last point joins the first). Its
/// orientation is that of the walk; resample.rs normalises it.
pub fn outer_boundary(bin: &Binarized, first: usize) -> Vec<Point> {
    let grid = Grid::new(bin);
    let w = bin.width() as usize;
    let (px, py) = ((first % w) as i64, (first / w) as i64);
    // The grid edge from the first pixel up to the background pixel above it is the left edge
    // of the cell whose top-left corner is that background pixel.
    let start = (px, py - 1, LEFT);
    let (mut cx, mut cy, mut entry) = start;
    let mut points = Vec::new();
    // Terminates: within each cell the pairing of crossed edges is an involution, so the step
    // (cell, entry edge) → (next cell, entry edge) is a permutation of the finitely many
    // crossed states, and the orbit of the start state is a cycle through it.
    loop {
        points.push(grid.crossing(cx, cy, entry));
        let exit = paired_edge(grid.case(cx, cy), entry);
        (cx, cy, entry) = match exit {
            TOP => (cx, cy - 1, BOTTOM),
            RIGHT => (cx + 1, cy, LEFT),
            BOTTOM => (cx, cy + 1, TOP),
            _ => (cx - 1, cy, RIGHT),
        };
        if (cx, cy, entry) == start {
            return points;
        }
    }
}

/// The signed field on the pixel-centre grid, with background beyond the image.
struct Grid<'a> {
    bin: &'a Binarized<'a>,
    width: i64,
    height: i64,
}

impl<'a> Grid<'a> {
    fn new(bin: &'a Binarized<'a>) -> Grid<'a> {
        Grid {
            bin,
            width: i64::from(bin.width()),
            height: i64::from(bin.height()),
        }
    }

    fn in_image(&self, x: i64, y: i64) -> bool {
        x >= 0 && y >= 0 && x < self.width && y < self.height
    }

    fn value(&self, x: i64, y: i64) -> Option<f32> {
        self.in_image(x, y)
            .then(|| self.bin.value((y * self.width + x) as usize))
    }

    fn inside(&self, x: i64, y: i64) -> bool {
        self.value(x, y).is_some_and(|h| h > 0.0)
    }

    /// Marching-squares case of the cell with top-left pixel (cx, cy): bit 0 top-left, 1
    /// top-right, 2 bottom-right, 3 bottom-left set when that pixel is on the object.
    fn case(&self, cx: i64, cy: i64) -> u8 {
        u8::from(self.inside(cx, cy))
            | u8::from(self.inside(cx + 1, cy)) << 1
            | u8::from(self.inside(cx + 1, cy + 1)) << 2
            | u8::from(self.inside(cx, cy + 1)) << 3
    }

    /// Where the iso-line h = 0 crosses an edge of the cell (cx, cy).
    fn crossing(&self, cx: i64, cy: i64, edge: u8) -> Point {
        let ((ax, ay), (bx, by)) = match edge {
            TOP => ((cx, cy), (cx + 1, cy)),
            RIGHT => ((cx + 1, cy), (cx + 1, cy + 1)),
            BOTTOM => ((cx, cy + 1), (cx + 1, cy + 1)),
            _ => ((cx, cy), (cx, cy + 1)),
        };
        let centre = |x: i64, y: i64| Point::new(x as f64 + 0.5, y as f64 + 0.5);
        let (a, b) = (centre(ax, ay), centre(bx, by));
        let t = match (self.value(ax, ay), self.value(bx, by)) {
            // One side is h > 0 and the other h ≤ 0, so ha − hb ≠ 0 and t ∈ [0, 1].
            (Some(ha), Some(hb)) => f64::from(ha) / (f64::from(ha) - f64::from(hb)),
            _ => 0.5,
        };
        a.lerp(b, t)
    }
}

/// The edge joined to `entry` by the iso-line inside a cell of the given case.
fn paired_edge(case: u8, entry: u8) -> u8 {
    match (case, entry) {
        // Object on the top-left/bottom-right diagonal: cut off the top-right and bottom-left
        // background corners, keeping the object's diagonal joined.
        (0b0101, TOP) => RIGHT,
        (0b0101, RIGHT) => TOP,
        (0b0101, BOTTOM) => LEFT,
        (0b0101, _) => BOTTOM,
        // Object on the top-right/bottom-left diagonal: cut off top-left and bottom-right.
        (0b1010, TOP) => LEFT,
        (0b1010, LEFT) => TOP,
        (0b1010, RIGHT) => BOTTOM,
        (0b1010, _) => RIGHT,
        _ => {
            let crossed = |e: u8| {
                let (a, b) = match e {
                    TOP => (0, 1),
                    RIGHT => (1, 2),
                    BOTTOM => (2, 3),
                    _ => (3, 0),
                };
                (case >> a & 1) != (case >> b & 1)
            };
            [TOP, RIGHT, BOTTOM, LEFT]
                .into_iter()
                .find(|&e| e != entry && crossed(e))
                .unwrap_or(entry)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contour::grey::GreyField;
    use crate::geometry::signed_area;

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

    fn first(f: &GreyField) -> usize {
        f.data.iter().position(|&g| g > 127.5).unwrap()
    }

    #[test]
    fn single_pixel_is_a_diamond_through_the_midpoints() {
        let f = field(&["...", ".#.", "..."]);
        let bin = Binarized::new(&f, 127, false);
        let pts = outer_boundary(&bin, first(&f));
        assert_eq!(pts.len(), 4);
        // h = ±127.5 on either side: every crossing is halfway between the pixel centres.
        for p in &pts {
            let d = (*p - Point::new(1.5, 1.5)).norm();
            assert!((d - 0.5).abs() < 1e-12, "{p:?}");
        }
        assert!((signed_area(&pts).abs() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn square_block_area_and_hole_ignored() {
        // A 4×4 block with a hole: the outer boundary is the octagon through the midpoints
        // between object and background centres, area 4² − 4·(½·½·½) = 15.5; the hole is not
        // part of it.
        let f = field(&["......", ".####.", ".#..#.", ".#..#.", ".####.", "......"]);
        let bin = Binarized::new(&f, 127, false);
        let pts = outer_boundary(&bin, first(&f));
        assert!((signed_area(&pts).abs() - 15.5).abs() < 1e-12);
        assert!(pts
            .iter()
            .all(|p| p.x <= 1.0 || p.x >= 5.0 || p.y <= 1.0 || p.y >= 5.0));
    }

    #[test]
    fn diagonal_pixels_are_one_component() {
        let f = field(&["....", ".#..", "..#.", "...."]);
        let bin = Binarized::new(&f, 127, false);
        let pts = outer_boundary(&bin, first(&f));
        // Two diamonds of area ½ joined through the saddle cell: the curve goes round both.
        assert_eq!(pts.len(), 8);
        let at_x = |x: f64| pts.iter().any(|p| (p.x - x).abs() < 1e-12);
        assert!(at_x(1.0) && at_x(3.0));
    }

    #[test]
    fn border_pixels_follow_the_image_edge() {
        let f = field(&["##.", "##.", "..."]);
        let bin = Binarized::new(&f, 127, false);
        let pts = outer_boundary(&bin, 0);
        assert!(pts.iter().any(|p| p.x == 0.0) && pts.iter().any(|p| p.y == 0.0));
        assert!(pts.iter().all(|p| p.x >= 0.0 && p.y >= 0.0));
        // The square [0, 2]² with its four corners cut by ⅛ px² triangles, as marching squares
        // cuts every corner of a block of pixels, including those at the image's corner.
        assert!((signed_area(&pts).abs() - 3.5).abs() < 1e-12);
    }

    #[test]
    fn sub_pixel_interpolation() {
        // A vertical edge between levels 255 and 0 at threshold 63: h = 191.5 and −63.5, so the
        // crossing lies 191.5/255 of the way from the object's centre.
        let f = field(&["....", ".##.", ".##.", "...."]);
        let bin = Binarized::new(&f, 63, false);
        let pts = outer_boundary(&bin, first(&f));
        let right = pts.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        assert!((right - (2.5 + 191.5 / 255.0)).abs() < 1e-6, "{right}");
    }
}
