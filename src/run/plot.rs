//! Pictures of runs as SVG, written by hand: a run's learning curve (best μ, training success
//! and step accuracy per iteration, as the paper's Figure 3) and a bench's grouped bars
//! (success and progress per environment, one bar per method, the spread over seeds as a
//! whisker). SVG leaves fonts to the viewer, so no font or native library is needed here.
//!
//! Every mark carries its data as attributes (`class`, `data-series`, `data-env`,
//! `data-method`, `data-mean`, …), so a test, or a script, can read the numbers back.

use std::fmt::Write as _;

use serde::Deserialize;

use super::curve::{IterationPoint, PointScores};

const WIDTH: f64 = 720.0;
/// Series colours (Okabe–Ito, readable by colour-blind viewers and in print).
const PALETTE: [&str; 8] = ["#0072B2", "#E69F00", "#009E73", "#CC79A7", "#56B4E9", "#D55E00", "#F0E442", "#000000"];

/// One cell of a bench: a method on an environment over seeds, as `bench` writes it to JSON.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BenchCell {
    pub env: String,
    pub method: String,
    #[serde(default)]
    pub model: String,
    /// Success rate per seed, 0–1.
    pub success: Vec<f64>,
    /// Progress rate per seed, 0–1.
    pub progress: Vec<f64>,
}

/// A line of the learning curve: its class, its legend, and the value it draws.
type Series = (&'static str, &'static str, fn(&PointScores) -> f64);
/// A panel of the bench picture: its metric, its axis label, and the values of a cell.
type Metric = (&'static str, &'static str, fn(&BenchCell) -> &[f64]);

/// Mean and sample standard deviation (0 for one value), as the bench table shows them.
pub fn mean_sd(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (0.0, 0.0);
    }
    let m = v.iter().sum::<f64>() / v.len() as f64;
    let var = if v.len() > 1 { v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64 } else { 0.0 };
    (m, var.sqrt())
}

/// Text for an SVG text node or attribute.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;").replace('\'', "&#39;")
}

/// The document being written: a fixed-width canvas with a title.
struct Svg {
    out: String,
}

impl Svg {
    fn new(height: f64, title: &str) -> Svg {
        let mut out = String::new();
        let _ = write!(
            out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}" font-family="sans-serif" font-size="12">"#
        );
        let _ = write!(out, "\n<title>{}</title>\n", esc(title));
        let _ = write!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
        let _ = write!(
            out,
            "\n<text class=\"title\" x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
            WIDTH / 2.0,
            esc(title)
        );
        Svg { out }
    }

    fn text(&mut self, x: f64, y: f64, anchor: &str, class: &str, s: &str) {
        let _ = writeln!(self.out, r#"<text class="{class}" x="{x:.1}" y="{y:.1}" text-anchor="{anchor}">{}</text>"#, esc(s));
    }

    fn line(&mut self, (x1, y1): (f64, f64), (x2, y2): (f64, f64), stroke: &str, class: &str) {
        let _ = writeln!(self.out, r#"<line class="{class}" x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{stroke}"/>"#);
    }

    fn raw(&mut self, s: &str) {
        self.out.push_str(s);
        self.out.push('\n');
    }

    fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }
}

/// A plot area and its y scale.
struct Frame {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    y_max: f64,
}

impl Frame {
    fn y(&self, v: f64) -> f64 {
        self.top + self.height * (1.0 - (v / self.y_max).clamp(0.0, 1.0))
    }

    /// Horizontal grid lines with their labels, and the axis title.
    fn y_axis(&self, svg: &mut Svg, ticks: &[f64], label: &str, fmt: &dyn Fn(f64) -> String) {
        for &t in ticks {
            let y = self.y(t);
            svg.line((self.left, y), (self.left + self.width, y), "#dddddd", "grid");
            svg.text(self.left - 6.0, y + 4.0, "end", "tick", &fmt(t));
        }
        svg.line((self.left, self.top), (self.left, self.top + self.height), "#333333", "axis");
        svg.line((self.left, self.top + self.height), (self.left + self.width, self.top + self.height), "#333333", "axis");
        let (x, y) = (self.left - 42.0, self.top + self.height / 2.0);
        let _ = writeln!(
            svg.out,
            r#"<text class="axis-label" x="{x:.1}" y="{y:.1}" text-anchor="middle" transform="rotate(-90 {x:.1} {y:.1})">{}</text>"#,
            esc(label)
        );
    }
}

/// A legend row at `y`: a swatch and a name per entry.
fn legend(svg: &mut Svg, y: f64, entries: &[(String, &str)]) {
    let mut x = 70.0;
    for (name, color) in entries {
        let _ = writeln!(
            svg.out,
            r#"<g class="legend-entry" data-name="{}"><rect x="{x:.1}" y="{:.1}" width="12" height="12" fill="{color}"/>"#,
            esc(name),
            y - 10.0
        );
        svg.text(x + 16.0, y, "start", "legend", name);
        svg.raw("</g>");
        x += 28.0 + 7.0 * name.chars().count() as f64;
    }
}

/// The learning curve of a run: one line per series over the iterations.
pub fn learning_curve_svg(title: &str, curve: &[IterationPoint]) -> String {
    let height = 400.0;
    let mut svg = Svg::new(height, title);
    let frame = Frame { left: 70.0, top: 60.0, width: WIDTH - 110.0, height: height - 130.0, y_max: 2.0 };
    frame.y_axis(&mut svg, &[0.0, 0.5, 1.0, 1.5, 2.0], "score", &|t| format!("{t:.1}"));
    let first = curve.first().map(|p| p.iteration).unwrap_or(0);
    let last = curve.last().map(|p| p.iteration).unwrap_or(0);
    let span = (last - first).max(1) as f64;
    // A single iteration sits in the middle rather than on the axis.
    let x = |it: u32| if last == first { frame.left + frame.width / 2.0 } else { frame.left + frame.width * f64::from(it - first) / span };
    for p in curve {
        svg.text(x(p.iteration), frame.top + frame.height + 18.0, "middle", "tick", &p.iteration.to_string());
    }
    svg.text(frame.left + frame.width / 2.0, frame.top + frame.height + 38.0, "middle", "axis-label", "iteration");
    // An iteration that adopted a person's edit not scored has no score to draw: a marked gap,
    // so the proposals' scores before the edit do not pass for the library's.
    for p in curve.iter().filter(|p| p.scores.is_none()) {
        let _ = writeln!(
            svg.out,
            r##"<g class="not-scored" data-iteration="{it}"><title>iteration {it}: a person's edit adopted not scored</title><line x1="{x:.1}" y1="{top:.1}" x2="{x:.1}" y2="{bottom:.1}" stroke="#999999" stroke-dasharray="4 4"/>"##,
            it = p.iteration,
            x = x(p.iteration),
            top = frame.top,
            bottom = frame.top + frame.height,
        );
        svg.text(x(p.iteration), frame.top - 6.0, "middle", "gap-label", "not scored");
        svg.raw("</g>");
    }
    let series: [Series; 3] = [
        ("best-mu", "best μ (p_succ + p_stepacc)", |s| s.mu),
        ("train-success", "training success (p_succ)", |s| s.p_succ),
        ("step-accuracy", "step accuracy (p_stepacc)", |s| s.p_stepacc),
    ];
    for (i, (id, name, value)) in series.iter().enumerate() {
        let color = PALETTE[i];
        let _ = writeln!(svg.out, r#"<g class="series" data-series="{id}" data-name="{}">"#, esc(name));
        // A line through each run of scored iterations; a gap breaks it.
        for run in curve.split(|p| p.scores.is_none()).filter(|run| run.len() > 1) {
            let pts: Vec<String> = run.iter().filter_map(|p| Some(format!("{:.1},{:.1}", x(p.iteration), frame.y(value(&p.scores?))))).collect();
            let _ = writeln!(svg.out, r#"<polyline fill="none" stroke="{color}" stroke-width="2" points="{}"/>"#, pts.join(" "));
        }
        for p in curve {
            let Some(scores) = p.scores else { continue };
            let v = value(&scores);
            let _ = writeln!(
                svg.out,
                r#"<circle class="point" cx="{:.1}" cy="{:.1}" r="4" fill="{color}" data-iteration="{}" data-value="{v:.4}"><title>{} at iteration {}: {v:.3}</title></circle>"#,
                x(p.iteration),
                frame.y(v),
                p.iteration,
                esc(name),
                p.iteration
            );
        }
        svg.raw("</g>");
    }
    let entries: Vec<(String, &str)> = series.iter().enumerate().map(|(i, (_, n, _))| (n.to_string(), PALETTE[i])).collect();
    legend(&mut svg, height - 18.0, &entries);
    svg.finish()
}

/// A bench: two panels (success, progress), a group of bars per environment, a bar per method.
pub fn bench_svg(title: &str, cells: &[BenchCell]) -> String {
    let mut envs: Vec<&str> = Vec::new();
    let mut methods: Vec<&str> = Vec::new();
    for c in cells {
        if !envs.contains(&c.env.as_str()) {
            envs.push(&c.env);
        }
        if !methods.contains(&c.method.as_str()) {
            methods.push(&c.method);
        }
    }
    let panel_h = 220.0;
    let height = 70.0 + 2.0 * (panel_h + 50.0) + 30.0;
    let mut svg = Svg::new(height, title);
    let metrics: [Metric; 2] = [("success", "success rate %", |c| &c.success), ("progress", "progress rate %", |c| &c.progress)];
    for (k, (metric, label, values)) in metrics.iter().enumerate() {
        let frame = Frame { left: 70.0, top: 50.0 + k as f64 * (panel_h + 50.0), width: WIDTH - 100.0, height: panel_h, y_max: 1.0 };
        let _ = writeln!(svg.out, r#"<g class="panel" data-metric="{metric}">"#);
        frame.y_axis(&mut svg, &[0.0, 0.25, 0.5, 0.75, 1.0], label, &|t| format!("{:.0}", 100.0 * t));
        let group_w = frame.width / envs.len().max(1) as f64;
        let bar_w = (group_w * 0.8 / methods.len().max(1) as f64).min(40.0);
        for (g, env) in envs.iter().enumerate() {
            let gx = frame.left + g as f64 * group_w;
            svg.text(gx + group_w / 2.0, frame.top + frame.height + 16.0, "middle", "group-label", env);
            let used = bar_w * methods.len() as f64;
            for (m, method) in methods.iter().enumerate() {
                let Some(cell) = cells.iter().find(|c| c.env == *env && c.method == *method) else { continue };
                let v = values(cell);
                let (mean, sd) = mean_sd(v);
                let x = gx + (group_w - used) / 2.0 + m as f64 * bar_w;
                let y = frame.y(mean);
                let _ = writeln!(
                    svg.out,
                    r#"<rect class="bar" x="{x:.1}" y="{y:.1}" width="{:.1}" height="{:.1}" fill="{}" data-env="{}" data-method="{}" data-metric="{metric}" data-mean="{mean:.4}" data-sd="{sd:.4}" data-seeds="{}"><title>{} on {}: {:.1}% ± {:.1} over {} seed(s)</title></rect>"#,
                    bar_w - 2.0,
                    frame.top + frame.height - y,
                    PALETTE[m % PALETTE.len()],
                    esc(env),
                    esc(method),
                    v.len(),
                    esc(method),
                    esc(env),
                    100.0 * mean,
                    100.0 * sd,
                    v.len()
                );
                if v.len() > 1 {
                    let cx = x + (bar_w - 2.0) / 2.0;
                    let (lo, hi) = (frame.y(mean - sd), frame.y(mean + sd));
                    svg.line((cx, lo), (cx, hi), "#333333", "spread");
                    svg.line((cx - 4.0, hi), (cx + 4.0, hi), "#333333", "spread-cap");
                    svg.line((cx - 4.0, lo), (cx + 4.0, lo), "#333333", "spread-cap");
                }
            }
        }
        svg.raw("</g>");
    }
    let entries: Vec<(String, &str)> = methods.iter().enumerate().map(|(i, m)| (m.to_string(), PALETTE[i % PALETTE.len()])).collect();
    legend(&mut svg, height - 14.0, &entries);
    svg.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(iteration: u32, p_succ: f64, p_stepacc: f64) -> IterationPoint {
        IterationPoint { iteration, candidate: 0, scores: Some(PointScores { mu: p_succ + p_stepacc, p_succ, p_stepacc }) }
    }

    #[test]
    fn an_iteration_adopted_not_scored_is_a_marked_gap_not_a_point() {
        let gap = IterationPoint { iteration: 1, candidate: 1, scores: None };
        let svg = learning_curve_svg("gap", &[point(0, 0.5, 0.5), gap, point(2, 1.0, 1.0), point(3, 1.0, 1.0)]);
        assert!(!svg.contains("data-iteration=\"1\" data-value"), "no point at the gap: {svg}");
        assert_eq!(svg.matches("class=\"point\"").count(), 9, "three scored iterations, three series");
        assert_eq!(svg.matches("class=\"not-scored\" data-iteration=\"1\"").count(), 1, "{svg}");
        assert!(svg.contains(">not scored</text>"), "{svg}");
        // The line does not run through the gap: iterations 2 and 3 are joined, 0 stands alone.
        assert_eq!(svg.matches("<polyline").count(), 3, "one line per series, after the gap: {svg}");
    }

    #[test]
    fn a_curve_has_three_series_with_a_point_per_iteration() {
        let svg = learning_curve_svg("gripper <learnact>", &[point(0, 0.33, 0.8), point(1, 0.67, 0.9), point(2, 1.0, 1.0)]);
        assert!(svg.starts_with("<svg ") && svg.ends_with("</svg>\n"));
        assert!(svg.contains("gripper &lt;learnact&gt;"), "titles are escaped");
        for id in ["best-mu", "train-success", "step-accuracy"] {
            assert!(svg.contains(&format!("data-series=\"{id}\"")), "{id}");
        }
        assert_eq!(svg.matches("class=\"point\"").count(), 9);
        assert!(svg.contains("data-iteration=\"2\" data-value=\"2.0000\""));
    }

    #[test]
    fn one_iteration_still_draws() {
        let svg = learning_curve_svg("one", &[point(0, 0.5, 0.5)]);
        assert!(!svg.contains("NaN") && !svg.contains("inf"), "{svg}");
    }

    #[test]
    fn bars_carry_mean_and_spread() {
        let cells = vec![
            BenchCell { env: "gripper".into(), method: "act".into(), model: "scripted".into(), success: vec![0.5, 1.0], progress: vec![1.0, 1.0] },
            BenchCell { env: "gripper".into(), method: "learnact".into(), model: "scripted".into(), success: vec![1.0], progress: vec![1.0] },
        ];
        let svg = bench_svg("bench", &cells);
        assert_eq!(svg.matches("class=\"bar\"").count(), 4);
        assert!(svg.contains(r#"data-env="gripper" data-method="act" data-metric="success" data-mean="0.7500" data-sd="0.3536""#), "{svg}");
        assert_eq!(svg.matches("class=\"spread\"").count(), 2, "whiskers only where there are seeds to spread over");
    }
}
