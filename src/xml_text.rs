//! Escaping text for XML documents the crate writes (the FMI modelDescription files and the
//! `.osim` export): one rule for element text and attribute values alike.

/// `s` with `& < > " '` escaped and line breaks as `&#10;` (which an attribute value would
/// otherwise turn into a space).
pub(crate) fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\n' => o.push_str("&#10;"),
            _ => o.push(c),
        }
    }
    o
}
