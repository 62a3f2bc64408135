//! Overlays: keypoints, candidate associations, line segments and text labels drawn onto frames,
//! and atomic PNG / animated-GIF writers.
//!
//! Decisions:
//! - Associations are given best first, each as its list of image points (p2p: 2 points;
//!   l2l: the 4 endpoints `a1, a2, b1, b2`; p2l: the point then the line's points). Each is drawn
//!   as a polyline through its points with a dot on every point. As in the seed paper's Fig. 7,
//!   the top-K (default 5) share one colour with width and opacity falling with rank, and the
//!   top-1 is drawn last, wider, opaque, in a highlight colour over a dark halo.
//! - Text uses the built-in 5×7 bitmap font ([`font`]): no font file is needed anywhere.
//! - Drawing never fails: anything outside the image is clipped.
//! - Files are written atomically (temporary file in the same directory, then rename), see
//!   [`write`](mod@write).

pub mod draw;
pub mod font;
pub mod write;

pub use write::{write_png, GifFrame, GifWriter};

use crate::ellipses::DetectedEllipse;
use crate::keypoints::Keypoint;
use crate::lines::LineSegment;
use draw::{fill_disc, fill_rect, stroke_circle, stroke_line};
use image::{Rgb, RgbImage};

/// Default colour of keypoint markers (amber).
pub const KEYPOINT_COLOUR: Rgb<u8> = Rgb([255, 200, 0]);
/// Default colour of line segments (green).
pub const SEGMENT_COLOUR: Rgb<u8> = Rgb([40, 230, 110]);
/// Default colour of the top-2…K associations (cyan).
pub const CANDIDATE_COLOUR: Rgb<u8> = Rgb([0, 190, 255]);
/// Default colour of the top-1 association (red).
pub const HIGHLIGHT_COLOUR: Rgb<u8> = Rgb([255, 40, 40]);
/// Colour of the dark halos under markers and the top-1.
pub const HALO_COLOUR: Rgb<u8> = Rgb([0, 0, 0]);

/// Draws each keypoint as a ring of `radius` pixels with a dark halo.
pub fn draw_keypoints(image: &mut RgbImage, keypoints: &[Keypoint], radius: f32, colour: Rgb<u8>) {
    for keypoint in keypoints {
        let centre = (keypoint.x, keypoint.y);
        stroke_circle(image, centre, radius, 3.0, HALO_COLOUR, 0.5);
        stroke_circle(image, centre, radius, 1.5, colour, 1.0);
    }
}

/// Draws each point as a filled dot of `radius` pixels with a dark halo.
pub fn draw_points(image: &mut RgbImage, points: &[[f32; 2]], radius: f32, colour: Rgb<u8>) {
    for &[x, y] in points {
        fill_disc(image, (x, y), radius + 1.0, HALO_COLOUR, 0.6);
        fill_disc(image, (x, y), radius, colour, 1.0);
    }
}

/// Draws each ellipse as a closed polyline (one chord per ≈ 4 px of perimeter) with dots at
/// its five conic points.
pub fn draw_ellipses(image: &mut RgbImage, ellipses: &[DetectedEllipse], width: f32, colour: Rgb<u8>) {
    for detected in ellipses {
        let e = &detected.ellipse;
        let chords = (e.perimeter() / 4.0).ceil().clamp(12.0, 400.0) as usize;
        let ring = e.points(chords, 0.0);
        for (k, a) in ring.iter().enumerate() {
            let b = ring[(k + 1) % chords];
            stroke_line(image, (a.x as f32, a.y as f32), (b.x as f32, b.y as f32), width, colour, 1.0);
        }
        for p in detected.conic_points() {
            fill_disc(image, (p.x as f32, p.y as f32), 0.5 * width + 1.5, colour, 1.0);
        }
    }
}

/// Draws each segment as a stroke of `width` pixels with dots at both endpoints.
pub fn draw_segments(image: &mut RgbImage, segments: &[LineSegment], width: f32, colour: Rgb<u8>) {
    for segment in segments {
        let (a, b) = ((segment.x1, segment.y1), (segment.x2, segment.y2));
        stroke_line(image, a, b, width + 2.0, HALO_COLOUR, 0.4);
        stroke_line(image, a, b, width, colour, 1.0);
        fill_disc(image, a, 0.5 * width + 1.0, colour, 1.0);
        fill_disc(image, b, 0.5 * width + 1.0, colour, 1.0);
    }
}

/// How ranked associations are drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct AssociationStyle {
    /// How many of the best associations to draw. Default 5.
    pub top_k: usize,
    /// Colour of ranks 2…K. Default [`CANDIDATE_COLOUR`].
    pub colour: Rgb<u8>,
    /// Colour of rank 1. Default [`HIGHLIGHT_COLOUR`].
    pub highlight_colour: Rgb<u8>,
    /// Line width of rank 1. Default 4.
    pub highlight_width: f32,
    /// Line width of rank 2 (falls linearly to `narrowest_width` at rank K). Default 3.
    pub widest_width: f32,
    /// Line width of rank K. Default 1.
    pub narrowest_width: f32,
    /// Opacity of rank 2 (falls linearly to `least_opacity` at rank K). Default 0.9.
    pub most_opacity: f32,
    /// Opacity of rank K. Default 0.35.
    pub least_opacity: f32,
    /// Radius of the dots on the points. Default 3.
    pub point_radius: f32,
}

impl Default for AssociationStyle {
    fn default() -> Self {
        AssociationStyle {
            top_k: 5,
            colour: CANDIDATE_COLOUR,
            highlight_colour: HIGHLIGHT_COLOUR,
            highlight_width: 4.0,
            widest_width: 3.0,
            narrowest_width: 1.0,
            most_opacity: 0.9,
            least_opacity: 0.35,
            point_radius: 3.0,
        }
    }
}

impl AssociationStyle {
    /// `(colour, width, opacity)` for rank `rank` (0 = best).
    pub fn appearance(&self, rank: usize) -> (Rgb<u8>, f32, f32) {
        if rank == 0 {
            return (self.highlight_colour, self.highlight_width, 1.0);
        }
        let steps = self.top_k.saturating_sub(2).max(1) as f32;
        let t = ((rank - 1) as f32 / steps).clamp(0.0, 1.0);
        let width = self.widest_width + t * (self.narrowest_width - self.widest_width);
        let opacity = self.most_opacity + t * (self.least_opacity - self.most_opacity);
        (self.colour, width, opacity)
    }
}

/// Draws the best `style.top_k` of `ranked` (best first), the top-1 last and highlighted.
pub fn draw_associations<P: AsRef<[[f32; 2]]>>(image: &mut RgbImage, ranked: &[P], style: &AssociationStyle) {
    let shown = ranked.len().min(style.top_k);
    for rank in (0..shown).rev() {
        let points = ranked[rank].as_ref();
        let (colour, width, opacity) = style.appearance(rank);
        if rank == 0 {
            for pair in points.windows(2) {
                stroke_line(image, tuple(pair[0]), tuple(pair[1]), width + 3.0, HALO_COLOUR, 0.5);
            }
        }
        for pair in points.windows(2) {
            stroke_line(image, tuple(pair[0]), tuple(pair[1]), width, colour, opacity);
        }
        for &point in points {
            let radius = style.point_radius + if rank == 0 { 1.0 } else { 0.0 };
            fill_disc(image, tuple(point), radius + 1.0, HALO_COLOUR, 0.5 * opacity);
            fill_disc(image, tuple(point), radius, colour, opacity);
        }
    }
}

fn tuple([x, y]: [f32; 2]) -> (f32, f32) {
    (x, y)
}

/// How a text label is drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelStyle {
    /// Size of one font pixel in image pixels. Default 2 (12 px per character).
    pub scale: u32,
    /// Text colour. Default white.
    pub colour: Rgb<u8>,
    /// Box behind the text and its opacity; `None` for no box. Default black at 0.6.
    pub background: Option<(Rgb<u8>, f32)>,
    /// Space between the text and the box edge, in image pixels. Default 3.
    pub padding: u32,
}

impl Default for LabelStyle {
    fn default() -> Self {
        LabelStyle { scale: 2, colour: Rgb([255, 255, 255]), background: Some((Rgb([0, 0, 0]), 0.6)), padding: 3 }
    }
}

/// Draws `text` (ASCII; `\n` starts a new line) with the box's top-left corner at `(x, y)`;
/// returns the box size.
pub fn draw_label(image: &mut RgbImage, (x, y): (i64, i64), text: &str, style: &LabelStyle) -> (u32, u32) {
    let (text_width, text_height) = draw::text_size(text, style.scale);
    let size = (text_width + 2 * style.padding, text_height + 2 * style.padding);
    if let Some((colour, opacity)) = style.background {
        fill_rect(image, (x, y), size, colour, opacity);
    }
    let origin = (x + style.padding as i64, y + style.padding as i64);
    draw::draw_text(image, origin, text, style.scale, style.colour);
    size
}
