//! PDF: each job at 1:1 on a page of the sheet's size (for checking and print-and-cut), each
//! layer in its own optional-content group, mountain red dash-dot, valley blue dashed, flat
//! green, cut black solid (styles that survive black-and-white printing).
//!
//! printpdf numbers its layers and the file ID from a process-wide counter; the layer ids are
//! set here and the ID is replaced by a hash of the content, so the bytes are deterministic.

use super::page::{Page, PageLayer, Shape};
use super::{WriteError, check_finite};
use crate::job::{Job, Role};
use glam::DVec2;
use printpdf::{
    BuiltinFont, Color, Layer as PdfLayer, LayerInternalId, Line, LineDashPattern, LinePoint, Mm,
    Op, PaintMode, PdfDocument, PdfFontHandle, PdfPage, PdfSaveOptions, Point, Polygon,
    PolygonRing, Pt, Rgb, TextItem, WindingOrder,
};

fn pt(mm: f64) -> Pt {
    Mm(mm as f32).into()
}

fn dash_of(role: Role, dash: Option<[f64; 2]>) -> LineDashPattern {
    match (role, dash) {
        (Role::Mountain, _) => LineDashPattern::new(0.0, &[6.0, 2.0, 1.0, 2.0]),
        (Role::Valley, _) => LineDashPattern::new(0.0, &[4.0, 2.0]),
        (_, Some([on, off])) => LineDashPattern::new(0.0, &[pt(on).0, pt(off).0]),
        _ => LineDashPattern::solid(),
    }
}

/// Baseline of a page's caption above the bottom edge, mm.
pub(crate) const CAPTION_Y_MM: f64 = 2.0;
/// The caption's largest cap height (7 pt), mm.
const CAPTION_MM: f64 = 7.0 * 25.4 / 72.0;
/// Helvetica's mean advance, in cap heights (a little wide, so the estimate errs long).
pub(crate) const CAPTION_ADVANCE: f64 = 0.56;

/// Where the caption goes in the bottom band: the widest stretch of it that no drawn layer
/// (pin holes, check marks, the orientation glyph) reaches, with the font shrunk to fit it.
/// Returns (x of the start, font size), mm.
pub(crate) fn caption_place(page: &Page, caption: &str) -> (f64, f64) {
    let band = CAPTION_Y_MM + CAPTION_MM + 1.0;
    let mut taken: Vec<(f64, f64)> = page
        .layers
        .iter()
        .flat_map(|l| l.paths.iter())
        .filter_map(|p| {
            let (lo, hi) = p
                .points
                .iter()
                .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), q| {
                    (lo.min(*q), hi.max(*q))
                });
            (lo.y < band).then_some((lo.x - 1.0, hi.x + 1.0))
        })
        .collect();
    taken.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut best, mut from) = ((1.0, 1.0), 1.0);
    for (a, b) in taken
        .into_iter()
        .chain([(page.size_mm.x - 1.0, f64::INFINITY)])
    {
        if a - from > best.1 - best.0 {
            best = (from, a);
        }
        from = from.max(b);
    }
    let chars = caption.chars().count().max(1) as f64;
    let size = CAPTION_MM.min((best.1 - best.0) / (chars * CAPTION_ADVANCE));
    (best.0, size.max(0.0))
}

/// Whether the PDF's font (built-in Helvetica, WinAnsi encoded: Latin-1 and some punctuation)
/// has the character.
pub fn shows(c: char) -> bool {
    (0x20u8..=0xFF).any(|b| printpdf::win_ansi_char(b) == c)
}

/// Text as the PDF writes it: a character the font does not have becomes `<U+XXXX>` (which
/// a reader can look up), not the `?` the encoding would print.
pub fn printable(text: &str) -> std::borrow::Cow<'_, str> {
    if text.chars().all(shows) {
        return text.into();
    }
    text.chars()
        .map(|c| {
            if shows(c) {
                c.to_string()
            } else {
                format!("<U+{:04X}>", c as u32)
            }
        })
        .collect::<String>()
        .into()
}

/// Write pages as a PDF.
pub fn write(pages_in: &[&Page], title: &str) -> Result<Vec<u8>, WriteError> {
    let mut doc = PdfDocument::new(title);
    let mut pages = Vec::new();
    for (page_index, page) in pages_in.iter().enumerate() {
        if !(page.points().all(|p| p.is_finite()) && page.size_mm.is_finite()) {
            return Err(WriteError::NotFinite {
                job: page.name.clone(),
            });
        }
        let mut ops = Vec::new();
        for (k, layer) in page.layers.iter().enumerate() {
            let id = LayerInternalId(format!("L{page_index}x{k}"));
            doc.resources.layers.map.insert(
                id.clone(),
                PdfLayer::new(&format!("{} {}", page.name, layer.name)),
            );
            ops.push(Op::BeginLayer { layer_id: id });
            layer_ops(layer, &mut ops);
            ops.push(Op::EndLayer);
        }
        caption_ops(page, &mut ops);
        pages.push(PdfPage::new(
            Mm(page.size_mm.x as f32),
            Mm(page.size_mm.y as f32),
            ops,
        ));
    }
    doc.with_pages(pages);
    Ok(save(&doc))
}

/// What a layer draws: its paths and labels in its role's colour, thickness and dash, and its
/// shapes (the guide's pictures) in their own colours.
fn layer_ops(layer: &PageLayer, ops: &mut Vec<Op>) {
    let col = colour(layer.rgb);
    ops.push(Op::SetOutlineColor { col: col.clone() });
    ops.push(Op::SetOutlineThickness {
        pt: Pt(if layer.role == Role::Cut { 0.6 } else { 0.4 }),
    });
    ops.push(Op::SetLineDashPattern {
        dash: dash_of(layer.role, layer.dash_mm),
    });
    for path in &layer.paths {
        ops.push(Op::DrawLine {
            line: Line {
                points: line_points(path),
                is_closed: path.closed,
            },
        });
    }
    if !layer.shapes.is_empty() {
        // Shapes draw solid, in their own colours and widths.
        ops.push(Op::SetLineDashPattern {
            dash: LineDashPattern::solid(),
        });
        let mut stroke = None;
        for shape in &layer.shapes {
            shape_ops(shape, &mut stroke, ops);
        }
    }
    for label in &layer.labels {
        ops.push(Op::StartTextSection);
        ops.push(Op::SetFillColor { col: col.clone() });
        ops.push(Op::SetFont {
            font: PdfFontHandle::Builtin(BuiltinFont::Helvetica),
            size: pt(label.height * 1.4),
        });
        ops.push(Op::SetTextCursor {
            pos: Point {
                x: pt(label.at.x),
                y: pt(label.at.y),
            },
        });
        ops.push(Op::ShowText {
            items: vec![TextItem::Text(printable(&label.text).into_owned())],
        });
        ops.push(Op::EndTextSection);
    }
}

/// A page's caption as printed (in the font's characters).
pub(crate) fn caption_text(page: &Page) -> String {
    printable(&page.caption).into_owned()
}

/// A colour (RGB 0-255) as the PDF takes it.
fn colour([r, g, b]: [u8; 3]) -> Color {
    Color::Rgb(Rgb {
        r: r as f32 / 255.0,
        g: g as f32 / 255.0,
        b: b as f32 / 255.0,
        icc_profile: None,
    })
}

/// A path's points in PDF points.
fn line_points(path: &crate::job::Path) -> Vec<LinePoint> {
    path.points
        .iter()
        .map(|p| LinePoint {
            p: Point {
                x: pt(p.x),
                y: pt(p.y),
            },
            bezier: false,
        })
        .collect()
}

/// A picture's polygon or line with its own colours (solid lines).
fn shape_ops(shape: &Shape, stroke: &mut Option<([u8; 3], f64)>, ops: &mut Vec<Op>) {
    let points = line_points(&shape.path);
    // Colour and width are set where they change: a picture of many faces is most of a guide.
    if let Some((rgb, width)) = shape.stroke {
        if stroke.map(|s| s.0) != Some(rgb) {
            ops.push(Op::SetOutlineColor { col: colour(rgb) });
        }
        if stroke.map(|s| s.1) != Some(width) {
            ops.push(Op::SetOutlineThickness { pt: pt(width) });
        }
        *stroke = Some((rgb, width));
    }
    match (shape.fill, shape.path.closed) {
        (Some(rgb), true) => {
            ops.push(Op::SetFillColor { col: colour(rgb) });
            ops.push(Op::DrawPolygon {
                polygon: Polygon {
                    rings: vec![PolygonRing { points }],
                    mode: if shape.stroke.is_some() {
                        PaintMode::FillStroke
                    } else {
                        PaintMode::Fill
                    },
                    winding_order: WindingOrder::NonZero,
                },
            });
        }
        _ => ops.push(Op::DrawLine {
            line: Line {
                points,
                is_closed: shape.path.closed,
            },
        }),
    }
}

/// A caption in the corner: what the page is and how to print it.
fn caption_ops(page: &Page, ops: &mut Vec<Op>) {
    let caption = caption_text(page);
    if !caption.is_empty() {
        ops.push(Op::StartTextSection);
        ops.push(Op::SetFillColor {
            col: colour([0, 0, 0]),
        });
        let (x, size_mm) = caption_place(page, &caption);
        ops.push(Op::SetFont {
            font: PdfFontHandle::Builtin(BuiltinFont::Helvetica),
            size: pt(size_mm),
        });
        ops.push(Op::SetTextCursor {
            pos: Point {
                x: pt(x),
                y: pt(CAPTION_Y_MM),
            },
        });
        ops.push(Op::ShowText {
            items: vec![TextItem::Text(caption)],
        });
        ops.push(Op::EndTextSection);
    }
}

/// The document's bytes, deterministic. printpdf's own save compresses every stream at zlib
/// level 9 (lopdf's `compress`), the slowest part of writing a big job; level 6 gives files
/// within a few per cent of the size in a fraction of the time. So: printpdf builds the lopdf
/// document, we compress and save.
fn save(doc: &PdfDocument) -> Vec<u8> {
    let mut warnings = Vec::new();
    let mut lo = doc.to_lopdf_document(
        &PdfSaveOptions {
            optimize: false,
            subset_fonts: true,
            secure: true,
            image_optimization: None,
        },
        &mut warnings,
    );
    for object in lo.objects.values_mut() {
        if let lopdf::Object::Stream(stream) = object {
            compress_stream(stream);
        }
    }
    let mut bytes = Vec::new();
    lo.save_to(&mut bytes)
        .expect("writing a PDF to memory does not fail");
    deterministic_id(bytes)
}

/// Zlib level of the content streams.
const STREAM_COMPRESSION: u32 = 6;

/// Flate-compress a stream that allows it and is not compressed yet, when that makes it
/// smaller (what lopdf's `Stream::compress` does, at `STREAM_COMPRESSION`).
fn compress_stream(stream: &mut lopdf::Stream) {
    use std::io::Write;
    if !stream.allows_compression || stream.dict.get(b"Filter").is_ok() {
        return;
    }
    let mut encoder =
        flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::new(STREAM_COMPRESSION));
    if encoder.write_all(&stream.content).is_err() {
        return;
    }
    let Ok(compressed) = encoder.finish() else {
        return;
    };
    if compressed.len() + 19 < stream.content.len() {
        stream.dict.set("Filter", "FlateDecode");
        stream.set_content(compressed);
    }
}

/// Replace the two strings of the trailer's `/ID` (printpdf fills them from a counter) by a
/// hash of everything before the trailer, keeping their length so no offset moves.
fn deterministic_id(mut bytes: Vec<u8>) -> Vec<u8> {
    let Some(at) = find_last(&bytes, b"/ID") else {
        return bytes;
    };
    let hash = fnv(&bytes[..at]);
    let mut i = at;
    let mut n = 0u64;
    while i < bytes.len() {
        if bytes[i] == b'(' {
            let start = i + 1;
            let Some(len) = bytes[start..].iter().position(|&c| c == b')') else {
                break;
            };
            for (k, b) in bytes[start..start + len].iter_mut().enumerate() {
                let h = hash.wrapping_add(n).rotate_left((k % 61) as u32);
                *b = b'a' + (h % 26) as u8;
            }
            n += 1;
            i = start + len;
            if n == 2 {
                break;
            }
        }
        i += 1;
    }
    bytes
}

fn find_last(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).rposition(|w| w == needle)
}

fn fnv(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf29ce484222325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    })
}

/// The PDF writer: a page per job, at 1:1.
pub struct Pdf;

impl super::Writer for Pdf {
    fn extension(&self) -> &'static str {
        "pdf"
    }
    fn about(&self) -> &'static str {
        "PDF per job at 1:1, layers by role (printing, checking, cutter software that imports PDF)"
    }
    fn reader(&self) -> &'static str {
        "qpdf (`--check`), pdfinfo (page size) and pdftoppm (renders)"
    }
    fn job_files(
        &self,
        job: &Job,
        _device: &crate::profile::Device,
    ) -> Result<Vec<super::JobFile>, WriteError> {
        check_finite(job)?;
        let page = Page::of_job(job);
        Ok(vec![super::JobFile::whole(
            job,
            write(&[&page], &job.stem())?,
        )])
    }
    /// printpdf keeps a process-wide id counter: the bytes depend on the order of writing.
    fn one_thread(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::job::{Label, Layer, Tool};
    use crate::test_support::TestJob;

    #[test]
    fn text_the_font_lacks_is_written_as_code_points() {
        assert!(shows('A') && shows('é') && shows('€') && shows('—'));
        assert!(!shows('テ') && !shows('Ω') && !shows('\u{7}'));
        assert_eq!(printable("Hocker für R&D — 1 €"), "Hocker für R&D — 1 €");
        assert_eq!(
            printable("テスト Hocker"),
            "<U+30C6><U+30B9><U+30C8> Hocker"
        );
        let mut notes = Layer::new(Role::Reference, Tool::none());
        notes.labels.push(Label {
            at: DVec2::new(10.0, 10.0),
            height: 3.0,
            text: "Ωmega stool".into(),
        });
        let job = TestJob::new("テスト", DVec2::new(210.0, 297.0))
            .thickness(0.0)
            .with(notes)
            .build();
        let bytes = write(&[&Page::of_job(&job)], "テスト").unwrap();
        let doc = lopdf::Document::load_mem(&bytes).unwrap();
        let text = doc.extract_text(&[1]).unwrap();
        assert!(text.contains("<U+03A9>mega stool"), "{text}");
        assert!(
            text.contains("<U+30C6><U+30B9><U+30C8> - front side"),
            "{text}"
        );
        assert!(!text.contains('?'), "{text}");
    }
}
