//! PNG pictures of the SVGs tuckplot draws (the load-deflection curve, the shaded part), for
//! readers that show no SVG: rendered by resvg, text in the system's sans-serif font.

use resvg::{tiny_skia, usvg};
use std::sync::OnceLock;

/// How wide a picture is rendered, pixels (the height keeps the SVG's proportion).
pub const WIDTH_PX: u32 = 1200;
/// The family the pictures' `sans-serif` text is set in, where the system has it.
const SANS_SERIF: &str = "DejaVu Sans";

/// A picture that could not be rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PngError {
    /// The SVG did not parse (a fault of ours: tuckplot wrote it).
    #[error("the picture's SVG does not parse: {0}")]
    Svg(String),
    /// A picture of no size, or too large to render.
    #[error("the picture is {0} x {1} px: nothing to render")]
    Size(u32, u32),
    /// The PNG could not be encoded.
    #[error("the PNG could not be encoded: {0}")]
    Encode(String),
}

/// The system's fonts, loaded once, `sans-serif` set in [`SANS_SERIF`].
fn fonts() -> &'static usvg::FontdbResolver {
    static FONTS: OnceLock<usvg::FontdbResolver> = OnceLock::new();
    FONTS.get_or_init(|| {
        usvg::FontdbResolver::new(|| {
            let mut db = usvg::fontdb::Database::new();
            db.load_system_fonts();
            db.set_sans_serif_family(SANS_SERIF);
            db
        })
    })
}

/// `svg` rendered `width_px` wide on white, as PNG bytes.
pub fn of_svg(svg: &str, width_px: u32) -> Result<Vec<u8>, PngError> {
    let options = usvg::Options::default();
    let resolvers = usvg::Resolvers {
        font: fonts(),
        ..usvg::Resolvers::default()
    };
    let tree = usvg::Tree::from_str(svg, &options, &resolvers)
        .map_err(|e| PngError::Svg(e.to_string()))?;
    let size = tree.size();
    let scale = width_px as f32 / size.width();
    let height_px = (size.height() * scale).ceil() as u32;
    let mut pixmap =
        tiny_skia::Pixmap::new(width_px, height_px).ok_or(PngError::Size(width_px, height_px))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| PngError::Encode(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_set_in_a_font_of_the_system() {
        // The sans-serif family resolves: a line of text leaves dark pixels.
        let svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"60mm\" height=\"10mm\" \
                   viewBox=\"0 0 60 10\" font-family=\"sans-serif\"><text x=\"2\" y=\"8\" \
                   font-size=\"7\">load 127.5 N</text></svg>";
        let image = tiny_skia::Pixmap::decode_png(&of_svg(svg, 600).unwrap()).unwrap();
        let dark = image.pixels().iter().filter(|c| c.red() < 128).count();
        assert!(dark > 200, "{dark} dark pixels: no font for sans-serif?");
    }

    #[test]
    fn a_picture_renders_at_its_width_and_proportion_with_its_colours_where_drawn() {
        // A 40 x 20 mm picture: a red square on the left half, nothing on the right.
        let svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40mm\" height=\"20mm\" \
                   viewBox=\"0 0 40 20\"><rect x=\"2\" y=\"2\" width=\"16\" height=\"16\" \
                   fill=\"#ff0000\"/></svg>";
        let png = of_svg(svg, 400).unwrap();
        let image = tiny_skia::Pixmap::decode_png(&png).unwrap();
        assert_eq!((image.width(), image.height()), (400, 200));
        let rgb = |x, y| {
            let c = image.pixel(x, y).unwrap();
            [c.red(), c.green(), c.blue(), c.alpha()]
        };
        assert_eq!(rgb(100, 100), [255, 0, 0, 255], "inside the square");
        assert_eq!(
            rgb(300, 100),
            [255, 255, 255, 255],
            "white where nothing is"
        );
        // The same SVG, the same bytes.
        assert_eq!(of_svg(svg, 400).unwrap(), png);
        assert!(matches!(of_svg("<svg", 400), Err(PngError::Svg(_))));
    }
}
