//! A small indenting XML writer for the `.osim` export. The normal dependency tree has no XML
//! writer (roxmltree only reads; hard-xml arrives only through a test dependency and writes
//! neither indentation nor comments), and an `.osim` file is meant to be read by people too.
//! Every text and attribute value is escaped here, and tests parse the output back with
//! roxmltree.
use std::fmt::Write as _;

/// Builds an XML document in memory, one element per line, indented by tabs as OpenSim does.
pub struct XmlWriter {
    out: String,
    open: Vec<String>,
}

use crate::xml_text::escape;

/// Shortest text that reads back to the same f64.
pub fn number(x: f64) -> String {
    format!("{x:?}")
}

/// Numbers separated by spaces (OpenSim's Vec3, Vec6 and arrays).
pub fn numbers(xs: &[f64]) -> String {
    xs.iter().map(|&x| number(x)).collect::<Vec<_>>().join(" ")
}

impl Default for XmlWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl XmlWriter {
    /// A document starting with the XML declaration.
    pub fn new() -> XmlWriter {
        XmlWriter { out: String::from("<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"), open: Vec::new() }
    }

    fn indent(&mut self) {
        for _ in 0..self.open.len() {
            self.out.push('\t');
        }
    }

    /// Opens `<tag attr="value" …>`.
    pub fn open(&mut self, tag: &str, attributes: &[(&str, &str)]) {
        self.indent();
        let _ = write!(self.out, "<{tag}");
        for (k, v) in attributes {
            let _ = write!(self.out, " {k}=\"{}\"", escape(v));
        }
        self.out.push_str(">\n");
        self.open.push(tag.to_string());
    }

    /// Opens `<tag name="name">`.
    pub fn open_named(&mut self, tag: &str, name: &str) {
        self.open(tag, &[("name", name)]);
    }

    /// Closes the innermost open element.
    pub fn close(&mut self) {
        if let Some(tag) = self.open.pop() {
            self.indent();
            let _ = writeln!(self.out, "</{tag}>");
        }
    }

    /// `<tag>text</tag>`, the text escaped.
    pub fn leaf(&mut self, tag: &str, text: &str) {
        self.indent();
        let _ = writeln!(self.out, "<{tag}>{}</{tag}>", escape(text));
    }

    /// `<tag>x</tag>` for one number.
    pub fn leaf_number(&mut self, tag: &str, x: f64) {
        self.leaf(tag, &number(x));
    }

    /// `<tag>x y z …</tag>`.
    pub fn leaf_numbers(&mut self, tag: &str, xs: &[f64]) {
        self.leaf(tag, &numbers(xs));
    }

    /// `<tag>true|false</tag>`.
    pub fn leaf_bool(&mut self, tag: &str, b: bool) {
        self.leaf(tag, if b { "true" } else { "false" });
    }

    /// `<!-- text -->`, one comment per line of `text`; "--", which a comment cannot hold,
    /// becomes "- -".
    pub fn comment(&mut self, text: &str) {
        for line in text.lines() {
            let mut safe = line.replace("--", "- -");
            while safe.contains("--") {
                safe = safe.replace("--", "- -");
            }
            if safe.ends_with('-') {
                safe.push(' ');
            }
            self.indent();
            let _ = writeln!(self.out, "<!-- {safe} -->");
        }
    }

    /// The document, every element closed.
    pub fn finish(mut self) -> String {
        while !self.open.is_empty() {
            self.close();
        }
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_parses_back_with_its_text_attributes_and_comments() {
        let mut w = XmlWriter::new();
        w.open_named("Model", "a&b \"q\" <m>");
        w.comment("two -- dashes ---\nsecond line-");
        w.leaf("credits", "x < y & z > 'w'");
        w.leaf_numbers("gravity", &[0.0, -9.80665, 1e-300]);
        w.leaf_bool("active", false);
        let text = w.finish();
        let doc = roxmltree::Document::parse(&text).expect("well-formed");
        let m = doc.root_element();
        assert_eq!(m.attribute("name"), Some("a&b \"q\" <m>"));
        let credits = m.children().find(|n| n.has_tag_name("credits")).unwrap();
        assert_eq!(credits.text(), Some("x < y & z > 'w'"));
        let g = m.children().find(|n| n.has_tag_name("gravity")).unwrap().text().unwrap();
        let v: Vec<f64> = g.split_whitespace().map(|s| s.parse().unwrap()).collect();
        assert_eq!(v, [0.0, -9.80665, 1e-300]);
        let comments: Vec<&str> = m.children().filter(|n| n.is_comment()).map(|n| n.text().unwrap()).collect();
        assert_eq!(comments.len(), 2);
        assert!(comments.iter().all(|c| !c.contains("--")), "{comments:?}");
    }
}
