//! A matrix as a heat map: cell (i, j) in the palette's colour of its value, lighter =
//! higher. For the affinity matrix Z of modal matching (eq. 9) rows are the initial shape's
//! nodes, columns the target's, and the matched pairs are ringed: a mutual-best match is the
//! darkest cell of its row and of its column.

use super::colormap::{Palette, Scale};
use super::draw::{self, Marker};
use super::frame::{ink_for, TARGET};
use super::legend::{self, nice_ticks, Legend};
use super::view::PixelRect;
use super::{canvas, text, RenderError};
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// A matrix to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatMap<'a> {
    /// The rows, all of the same length.
    pub values: &'a [Vec<f64>],
    /// Cells to ring, as (row, column).
    pub marks: &'a [(usize, usize)],
    /// The quantity, for the legend, e.g. "affinity Z (eq. 9)".
    pub title: &'a str,
    /// Its unit; empty for none.
    pub unit: &'a str,
    /// Whether to draw any text: the indices, the caption and the colour bar
    /// ([`heatmap_legend`]). Without, the cells take the whole picture and a page writes its
    /// own. Without the `font` feature no picture has text, whatever this says.
    pub labels: bool,
}

/// The colour bar of a heat map: its quantity over the range of its values.
pub fn heatmap_legend<'a>(map: &HeatMap<'a>, palette: Palette) -> Legend<'a> {
    Legend {
        title: map.title,
        unit: map.unit,
        scale: Scale::of(map.values.iter().flatten().copied())
            .unwrap_or(Scale { min: 0.0, max: 0.0 }),
        palette,
    }
}

/// Draws the matrix with square cells as large as fit, row 0 at the top, labelled with row
/// and column indices, and a colour-bar legend below.
pub fn heatmap(
    map: &HeatMap,
    palette: Palette,
    width: u32,
    height: u32,
) -> Result<Pixmap, RenderError> {
    let rows = map.values.len();
    let cols = map.values.first().map_or(0, |r| r.len());
    if rows == 0 || cols == 0 {
        return Err(RenderError::EmptyMatrix);
    }
    if let Some((row, r)) = map.values.iter().enumerate().find(|(_, r)| r.len() != cols) {
        return Err(RenderError::Length {
            what: "matrix row",
            step: row,
            expected: cols,
            got: r.len(),
        });
    }
    if map.values.iter().flatten().any(|v| !v.is_finite()) {
        return Err(RenderError::NonFinite { what: "matrix" });
    }
    if let Some(&(i, j)) = map.marks.iter().find(|&&(i, j)| i >= rows || j >= cols) {
        return Err(RenderError::PairOutOfRange {
            a: i,
            b: j,
            m: rows,
            n: cols,
        });
    }
    let lg = heatmap_legend(map, palette);
    let scale = lg.scale;
    let bg = palette.background();
    let ink = ink_for(bg);
    let mut p = canvas(width, height, bg)?;
    let ts = text::scale_for(width, height);
    let s = ts as f64;
    let lh = text::height(ts) as f64;
    let row_ticks = nice_ticks(0.0, (rows - 1).max(1) as f64, 6);
    let label_w = row_ticks
        .iter()
        .map(|(_, l)| text::width(l, ts))
        .max()
        .unwrap_or(0) as f64;
    let labels = map.labels && text::AVAILABLE;
    let (left, top, bottom, right) = if labels {
        (
            label_w + 10.0 * s,
            lh + 12.0 * s,
            legend::height(ts) as f64 + lh + 22.0 * s,
            10.0 * s,
        )
    } else {
        (0.0, 0.0, 0.0, 0.0)
    };
    let avail_w = (width as f64 - left - right).max(1.0);
    let avail_h = (height as f64 - top - bottom).max(1.0);
    let cell = (avail_w / cols as f64).min(avail_h / rows as f64);
    let (x0, y0) = (left, top);
    let (x1, y1) = (x0 + cell * cols as f64, y0 + cell * rows as f64);

    let lut: Vec<PremultipliedColorU8> = (0..256)
        .map(|k| {
            let [r, g, b, _] = palette.color(k as f64 / 255.0);
            PremultipliedColorU8::from_rgba(r, g, b, 255)
                .unwrap_or(PremultipliedColorU8::TRANSPARENT)
        })
        .collect();
    let w = width as usize;
    let pixels = p.pixels_mut();
    for y in (y0.ceil() as usize)..(y1.floor() as usize).min(height as usize) {
        let i = (((y as f64 + 0.5 - y0) / cell) as usize).min(rows - 1);
        let row = &map.values[i];
        for x in (x0.ceil() as usize)..(x1.floor() as usize).min(w) {
            let j = (((x as f64 + 0.5 - x0) / cell) as usize).min(cols - 1);
            pixels[y * w + x] = lut[(scale.t(row[j]) * 255.0).round() as usize];
        }
    }
    let centres: Vec<(f32, f32)> = map
        .marks
        .iter()
        .map(|&(i, j)| {
            (
                (x0 + (j as f64 + 0.5) * cell) as f32,
                (y0 + (i as f64 + 0.5) * cell) as f32,
            )
        })
        .collect();
    draw::markers(
        &mut p,
        &centres,
        Marker::Ring,
        (cell * 0.45).max(1.5) as f32,
        TARGET,
    );

    if !labels {
        return Ok(p);
    }
    for (v, label) in &row_ticks {
        if v.fract() != 0.0 || *v as usize >= rows {
            continue;
        }
        let y = y0 + (v + 0.5) * cell - lh / 2.0;
        let lx = x0 - 6.0 * s - text::width(label, ts) as f64;
        text::draw(&mut p, lx as i32, y as i32, label, ts, ink);
    }
    for (v, label) in nice_ticks(0.0, (cols - 1).max(1) as f64, 6) {
        if v.fract() != 0.0 || v as usize >= cols {
            continue;
        }
        let x = x0 + (v + 0.5) * cell - text::width(&label, ts) as f64 / 2.0;
        text::draw(&mut p, x as i32, (y1 + 4.0 * s) as i32, &label, ts, ink);
    }
    let room = width as f64 - x0 - 6.0 * s;
    let long = "rows: initial nodes, columns: target nodes, rings: matches";
    let short = "rows: A, columns: B, rings: matches";
    let caption = if text::width(long, ts) as f64 <= room {
        long.to_string()
    } else {
        text::fit(short, room, ts)
    };
    text::draw(&mut p, x0 as i32, (4.0 * s) as i32, &caption, ts, ink);
    let la = PixelRect {
        x: 12.0 * s,
        y: height as f64 - legend::height(ts) as f64 - 6.0 * s,
        width: (width as f64 * 0.6).clamp(1.0, 480.0 * s),
        height: legend::height(ts) as f64,
    };
    legend::draw(&mut p, &lg, la, ink, ts);
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_take_the_colour_of_their_value() {
        // 2×3 matrix, values 0..5: row 0 = 0 1 2, row 1 = 3 4 5.
        let values = vec![vec![0.0, 1.0, 2.0], vec![3.0, 4.0, 5.0]];
        let map = HeatMap {
            values: &values,
            marks: &[],
            title: "z",
            unit: "",
            labels: true,
        };
        let p = heatmap(&map, Palette::Grey, 300, 260).unwrap();
        // At this size the cells are about 86 px square, from y = 20 to 193: rows 60 and 150
        // cross the two rows of cells. Left to right, each must show its three values' greys
        // in order, each over most of a cell's width.
        let expected = |v: f64| Palette::Grey.color(v / 5.0)[0];
        for (y, row) in [(60, &values[0]), (150, &values[1])] {
            let greys: Vec<u8> = (0..300).map(|x| p.pixel(x, y).unwrap().red()).collect();
            let mut runs: Vec<(u8, usize)> = Vec::new();
            for g in greys {
                match runs.last_mut() {
                    Some((last, n)) if *last == g => *n += 1,
                    _ => runs.push((g, 1)),
                }
            }
            let cells: Vec<u8> = runs.iter().filter(|r| r.1 > 60).map(|r| r.0).collect();
            let want: Vec<u8> = row.iter().map(|&v| expected(v)).collect();
            assert_eq!(cells, want, "row at y = {y}");
        }
    }

    #[test]
    fn without_labels_the_cells_take_the_whole_picture_and_the_legend_is_the_values_range() {
        let values = vec![vec![0.0, 1.0], vec![2.0, 5.0]];
        let map = HeatMap {
            values: &values,
            marks: &[],
            title: "z",
            unit: "",
            labels: false,
        };
        // 200 × 200 in 2 × 2 cells of 100 px: each quarter is its value's grey, corner to
        // corner, with no margin, index, caption or colour bar.
        let p = heatmap(&map, Palette::Grey, 200, 200).unwrap();
        let grey = |v: f64| Palette::Grey.color(v / 5.0)[0];
        for (x, y, v) in [(1, 1, 0.0), (198, 1, 1.0), (1, 198, 2.0), (198, 198, 5.0)] {
            assert_eq!(p.pixel(x, y).unwrap().red(), grey(v), "({x}, {y})");
        }
        let lg = heatmap_legend(&map, Palette::Grey);
        assert_eq!((lg.scale.min, lg.scale.max, lg.title), (0.0, 5.0, "z"));
    }

    #[test]
    fn refuses_bad_matrices() {
        let ragged = vec![vec![0.0, 1.0], vec![2.0]];
        let map = HeatMap {
            values: &ragged,
            marks: &[],
            title: "",
            unit: "",
            labels: true,
        };
        assert!(matches!(
            heatmap(&map, Palette::Viridis, 100, 100),
            Err(RenderError::Length { step: 1, .. })
        ));
        let empty: Vec<Vec<f64>> = Vec::new();
        let map = HeatMap {
            values: &empty,
            ..map
        };
        assert_eq!(
            heatmap(&map, Palette::Viridis, 100, 100).unwrap_err(),
            RenderError::EmptyMatrix
        );
        let square = vec![vec![0.0, 1.0], vec![2.0, 3.0]];
        let map = HeatMap {
            values: &square,
            marks: &[(0, 2)],
            ..map
        };
        assert!(matches!(
            heatmap(&map, Palette::Viridis, 100, 100),
            Err(RenderError::PairOutOfRange { .. })
        ));
    }
}
