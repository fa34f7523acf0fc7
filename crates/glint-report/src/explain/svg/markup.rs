//! Writing SVG elements: numbers rounded to a tenth of a pixel, text escaped for XML.

use glint_core::math::Vec2;
use std::fmt::Write;

/// An SVG document being written.
#[derive(Debug, Default)]
pub struct Markup {
    body: String,
}

impl Markup {
    pub fn raw(&mut self, element: &str) {
        self.body.push_str(element);
        self.body.push('\n');
    }

    pub fn line(&mut self, from: Vec2, to: Vec2, style: &str) {
        let _ = writeln!(
            self.body,
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" {style}/>"#,
            from.x, from.y, to.x, to.y
        );
    }

    pub fn circle(&mut self, center: Vec2, radius: f32, style: &str) {
        let _ = writeln!(self.body, r#"<circle cx="{:.1}" cy="{:.1}" r="{radius:.1}" {style}/>"#, center.x, center.y);
    }

    /// An ellipse with its first axis turned `degrees` clockwise on the page.
    pub fn ellipse(&mut self, center: Vec2, radii: Vec2, degrees: f32, style: &str) {
        let _ = writeln!(
            self.body,
            r#"<ellipse cx="{:.1}" cy="{:.1}" rx="{:.1}" ry="{:.1}" transform="rotate({degrees:.2} {:.1} {:.1})" {style}/>"#,
            center.x, center.y, radii.x, radii.y, center.x, center.y
        );
    }

    pub fn polygon(&mut self, points: &[Vec2], style: &str) {
        let coordinates: Vec<String> = points.iter().map(|point| format!("{:.1},{:.1}", point.x, point.y)).collect();
        let _ = writeln!(self.body, r#"<polygon points="{}" {style}/>"#, coordinates.join(" "));
    }

    pub fn rect(&mut self, top_left: Vec2, size: Vec2, style: &str) {
        let _ = writeln!(
            self.body,
            r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" {style}/>"#,
            top_left.x, top_left.y, size.x, size.y
        );
    }

    /// Text whose baseline starts at `at`; `content` is escaped.
    pub fn text(&mut self, at: Vec2, content: &str, style: &str) {
        let _ = writeln!(self.body, r#"<text x="{:.1}" y="{:.1}" {style}>{}</text>"#, at.x, at.y, escape(content));
    }

    /// The finished document of `size` pixels, with its title and the arrowhead markers the
    /// rays use.
    pub fn finish(self, size: Vec2, title: &str) -> String {
        let mut document = String::new();
        let _ = writeln!(
            document,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"#,
            w = size.x.ceil(),
            h = size.y.ceil()
        );
        let _ = writeln!(document, "<title>{}</title>", escape(title));
        document.push_str("<defs>\n");
        for (name, color) in super::style::ARROW_COLORS {
            let _ = writeln!(
                document,
                r#"<marker id="arrow-{name}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="{color}"/></marker>"#
            );
        }
        document.push_str("</defs>\n");
        document.push_str(&self.body);
        document.push_str("</svg>\n");
        document
    }
}

/// `text` with XML's five special characters replaced by entities.
pub fn escape(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for character in text.chars() {
        match character {
            '&' => escaped.push_str("&amp;"),
            '<' => escaped.push_str("&lt;"),
            '>' => escaped.push_str("&gt;"),
            '"' => escaped.push_str("&quot;"),
            '\'' => escaped.push_str("&apos;"),
            other => escaped.push(other),
        }
    }
    escaped
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_five_characters_are_escaped() {
        assert_eq!(escape(r#"a<b & "c" 'd'>"#), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
    }
}
