//! Line charts: one or more panels of y(x) series, each panel with its own
//! axes, for time profiles such as seed 001 Fig. 6 (stiffness and its bounds).
use super::svg::{escape, header, line, text, PALETTE};
use super::ticks::{nice_ticks, tick_label};
use super::PlotError;
use std::fmt::Write;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineStyle {
    Solid,
    Dashed,
    Dotted,
}

impl LineStyle {
    fn dasharray(self) -> &'static str {
        match self {
            LineStyle::Solid => "",
            LineStyle::Dashed => r#" stroke-dasharray="6,3""#,
            LineStyle::Dotted => r#" stroke-dasharray="1.5,2.5""#,
        }
    }
}

/// One curve. Non-finite y values leave a gap instead of a spike to zero.
#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    pub style: LineStyle,
    /// Index into the colour cycle; series of one quantity share a colour.
    pub colour: usize,
}

impl Series {
    pub fn new(name: impl Into<String>, xs: Vec<f64>, ys: Vec<f64>, style: LineStyle, colour: usize) -> Self {
        Series { name: name.into(), xs, ys, style, colour }
    }
}

#[derive(Clone, Debug, Default)]
pub struct LinePanel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
}

/// Panels laid out on a grid, `columns` wide.
#[derive(Clone, Debug)]
pub struct Figure {
    pub title: String,
    pub panels: Vec<LinePanel>,
    pub columns: usize,
    pub panel_width: f64,
    pub panel_height: f64,
}

const MARGIN_L: f64 = 62.0;
const MARGIN_R: f64 = 14.0;
const MARGIN_T: f64 = 26.0;
const MARGIN_B: f64 = 40.0;
const LEGEND_H: f64 = 14.0;

impl Figure {
    pub fn new(title: impl Into<String>, panels: Vec<LinePanel>, columns: usize) -> Self {
        Figure { title: title.into(), panels, columns, panel_width: 360.0, panel_height: 240.0 }
    }

    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.panels.is_empty() {
            return Err(PlotError::Layout("a figure needs at least one panel".into()));
        }
        if self.columns == 0 {
            return Err(PlotError::Layout("columns must be at least 1".into()));
        }
        let rows = self.panels.len().div_ceil(self.columns);
        let title_h = if self.title.is_empty() { 0.0 } else { 28.0 };
        let cell_h = self.panel_height + self.legend_height();
        let width = self.columns as f64 * self.panel_width;
        let height = title_h + rows as f64 * cell_h;
        let mut out = String::new();
        header(&mut out, width, height);
        if !self.title.is_empty() {
            text(&mut out, width / 2.0, 19.0, "middle", r#"font-size="14" font-weight="bold""#, &self.title);
        }
        for (i, panel) in self.panels.iter().enumerate() {
            let x0 = (i % self.columns) as f64 * self.panel_width;
            let y0 = title_h + (i / self.columns) as f64 * cell_h;
            draw_panel(&mut out, panel, x0, y0, self.panel_width, self.panel_height)?;
        }
        out.push_str("</svg>\n");
        Ok(out)
    }

    fn legend_height(&self) -> f64 {
        let most = self.panels.iter().map(|p| p.series.len()).max().unwrap_or(0);
        // Two legend entries per line.
        most.div_ceil(2) as f64 * LEGEND_H
    }
}

fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.filter(|v| v.is_finite()).fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

fn draw_panel(out: &mut String, p: &LinePanel, x0: f64, y0: f64, w: f64, h: f64) -> Result<(), PlotError> {
    for s in &p.series {
        if s.xs.len() != s.ys.len() {
            return Err(PlotError::LengthMismatch { series: s.name.clone(), xs: s.xs.len(), ys: s.ys.len() });
        }
    }
    let what = || PlotError::NoFiniteData { what: format!("panel \"{}\"", p.title) };
    let (xlo, xhi) = finite_range(p.series.iter().flat_map(|s| s.xs.iter().copied())).ok_or_else(what)?;
    let (ylo, yhi) = finite_range(
        p.series.iter().flat_map(|s| s.xs.iter().zip(&s.ys).filter(|(x, _)| x.is_finite()).map(|(_, y)| *y)),
    )
    .ok_or_else(what)?;
    let (xlo, xhi, xt) = nice_ticks(xlo, xhi, 6);
    let (ylo, yhi, yt) = nice_ticks(ylo, yhi, 5);
    let (ax, ay) = (x0 + MARGIN_L, y0 + MARGIN_T);
    let (aw, ah) = (w - MARGIN_L - MARGIN_R, h - MARGIN_T - MARGIN_B);
    let px = |x: f64| ax + (x - xlo) / (xhi - xlo) * aw;
    let py = |y: f64| ay + ah - (y - ylo) / (yhi - ylo) * ah;

    text(out, x0 + w / 2.0, y0 + 16.0, "middle", r#"font-weight="bold""#, &p.title);
    let _ = writeln!(out, r##"<rect x="{ax:.1}" y="{ay:.1}" width="{aw:.1}" height="{ah:.1}" fill="none" stroke="#444"/>"##);
    let xstep = xt.get(1).map_or(1.0, |b| b - xt[0]);
    for &t in &xt {
        line(out, px(t), ay + ah, px(t), ay + ah + 4.0, "#444", 1.0);
        text(out, px(t), ay + ah + 15.0, "middle", "", &tick_label(t, xstep));
    }
    let ystep = yt.get(1).map_or(1.0, |b| b - yt[0]);
    for &t in &yt {
        line(out, ax - 4.0, py(t), ax, py(t), "#444", 1.0);
        line(out, ax, py(t), ax + aw, py(t), "#e5e5e5", 0.5);
        text(out, ax - 6.0, py(t) + 4.0, "end", "", &tick_label(t, ystep));
    }
    text(out, ax + aw / 2.0, y0 + h - 6.0, "middle", "", &p.x_label);
    let (lx, ly) = (x0 + 13.0, ay + ah / 2.0);
    text(out, lx, ly, "middle", &format!(r#"transform="rotate(-90 {lx:.1} {ly:.1})""#), &p.y_label);

    for s in &p.series {
        let colour = PALETTE[s.colour % PALETTE.len()];
        // A non-finite point ends the current polyline: gaps, not spikes.
        let mut pts = String::new();
        let mut flush = |pts: &mut String| {
            if !pts.is_empty() {
                let _ = writeln!(
                    out,
                    r#"<polyline fill="none" stroke="{colour}" stroke-width="1.4"{} points="{}"><title>{}</title></polyline>"#,
                    s.style.dasharray(),
                    pts.trim_end(),
                    escape(&s.name)
                );
                pts.clear();
            }
        };
        for (&x, &y) in s.xs.iter().zip(&s.ys) {
            if x.is_finite() && y.is_finite() {
                let _ = write!(pts, "{:.2},{:.2} ", px(x), py(y));
            } else {
                flush(&mut pts);
            }
        }
        flush(&mut pts);
    }
    for (i, s) in p.series.iter().enumerate() {
        let colour = PALETTE[s.colour % PALETTE.len()];
        let ex = x0 + MARGIN_L + (i % 2) as f64 * (w - MARGIN_L) / 2.0;
        let ey = y0 + h + (i / 2) as f64 * LEGEND_H;
        let _ = writeln!(
            out,
            r#"<line x1="{:.1}" y1="{ey:.1}" x2="{:.1}" y2="{ey:.1}" stroke="{colour}" stroke-width="1.6"{}/>"#,
            ex,
            ex + 22.0,
            s.style.dasharray()
        );
        text(out, ex + 26.0, ey + 4.0, "start", "", &s.name);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel() -> LinePanel {
        let xs: Vec<f64> = (0..50).map(|i| i as f64 * 0.024).collect();
        LinePanel {
            title: "elbow flexion".into(),
            x_label: "time (s)".into(),
            y_label: "R (N·m/rad)".into(),
            series: vec![
                Series::new("R", xs.clone(), xs.iter().map(|t| 40.0 + 10.0 * t).collect(), LineStyle::Solid, 0),
                Series::new("R_max", xs.clone(), xs.iter().map(|t| 200.0 - t).collect(), LineStyle::Dotted, 1),
            ],
        }
    }

    #[test]
    fn figure_has_a_polyline_per_series_and_legend_names() {
        let svg = Figure::new("Joint stiffness", vec![panel(), panel()], 2).to_svg().unwrap();
        assert_eq!(svg.matches("<polyline").count(), 4);
        assert!(svg.contains(">R_max</text>") && svg.contains("Joint stiffness"));
        assert!(svg.starts_with("<?xml") && svg.trim_end().ends_with("</svg>"));
    }

    #[test]
    fn nan_values_split_the_line() {
        let mut p = panel();
        p.series[0].ys[20] = f64::NAN;
        let svg = Figure::new("", vec![p], 1).to_svg().unwrap();
        assert_eq!(svg.matches("<polyline").count(), 3, "one gap makes two polylines");
        assert!(!svg.contains("NaN"));
    }

    #[test]
    fn bad_input_is_an_error_naming_it() {
        let mut p = panel();
        p.series[1].ys.pop();
        let e = Figure::new("", vec![p], 1).to_svg().unwrap_err();
        assert!(e.to_string().contains("R_max") && e.to_string().contains("49"), "{e}");
        let empty = LinePanel { title: "wrist".into(), ..Default::default() };
        let e = Figure::new("", vec![empty], 1).to_svg().unwrap_err();
        assert!(e.to_string().contains("wrist"), "{e}");
        assert!(Figure::new("", vec![], 1).to_svg().is_err());
    }

    #[test]
    fn text_is_escaped() {
        let mut p = panel();
        p.title = "R<sub> & \"bounds\"".into();
        let svg = Figure::new("", vec![p], 1).to_svg().unwrap();
        assert!(svg.contains("R&lt;sub&gt; &amp; &quot;bounds&quot;"));
    }
}
