//! Loss-curve PNG of a training run (plotters' bitmap backend, text in the bundled DejaVu Sans
//! Mono font, PNG encoding by the `image` crate, written atomically).

use crate::error::{ModelError, Result};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

/// DejaVu Sans Mono (Bitstream Vera licence, see `assets/DejaVuSansMono-LICENSE.txt`).
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSansMono.ttf");
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The bundled font is a valid TrueType file; a failure only leaves text undrawn.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Draws named series of (step, value) against the step (log scale) into `path` (PNG,
/// 960 x 540); non-positive and non-finite values are left out.
pub fn plot_series(path: &Path, title: &str, series: &[(&str, Vec<(usize, f32)>)]) -> Result<()> {
    register_font();
    let (w, h) = (960u32, 540u32);
    let mut buf = vec![255u8; (w * h * 3) as usize];
    draw(&mut buf, (w, h), title, series)
        .map_err(|e| ModelError::Invalid(format!("{}: drawing the loss curve: {e}", path.display())))?;
    let img =
        image::RgbImage::from_raw(w, h, buf).ok_or_else(|| ModelError::Invalid("loss-curve buffer size".into()))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp{}", std::process::id()));
    img.save_with_format(&tmp, image::ImageFormat::Png)
        .map_err(|e| ModelError::Invalid(format!("{}: {e}", tmp.display())))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        ModelError::io(path, e)
    })
}

const PALETTE: [RGBColor; 6] = [
    BLACK,
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

fn draw(
    buf: &mut [u8],
    size: (u32, u32),
    title: &str,
    series: &[(&str, Vec<(usize, f32)>)],
) -> std::result::Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::with_buffer(buf, size).into_drawing_area();
    root.fill(&WHITE)?;
    let values = series.iter().flat_map(|(_, pts)| pts.iter().map(|p| p.1)).filter(|v| v.is_finite() && *v > 0.0);
    let (lo, hi) = values.fold((f32::INFINITY, 0.0f32), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let (lo, hi) = if lo.is_finite() && hi > lo { (lo * 0.8, hi * 1.25) } else { (1e-4, 1.0) };
    let last = series.iter().filter_map(|(_, pts)| pts.last().map(|p| p.0)).max().unwrap_or(1).max(1);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .build_cartesian_2d(0usize..last, (lo..hi).log_scale())?;
    chart.configure_mesh().x_desc("step").y_desc("loss").label_style(("sans-serif", 14)).draw()?;
    for (i, (name, pts)) in series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let pts: Vec<(usize, f32)> = pts.iter().copied().filter(|(_, v)| v.is_finite() && *v > 0.0).collect();
        if pts.is_empty() {
            continue;
        }
        chart
            .draw_series(LineSeries::new(pts, color.stroke_width(2)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}
