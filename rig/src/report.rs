//! Pieces of the static HTML conformance report (`glemu-report`): which picture a scene is
//! judged against, the difference heat map, HTML escaping, a converter for the Markdown pipe
//! tables of tests/README.md, and a reader for the JSON glemu-bench and glemu-startup write. No dependencies:
//! the report must build wherever the rig builds.

use crate::impls::Impl;
use crate::picture::Picture;
use crate::scenes::SOFTPIPE_REFERENCE;

/// The implementation glemu is compared with for `scene`, and why when it is not llvmpipe.
pub fn reference(scene: &str) -> (Impl, Option<&'static str>) {
    match SOFTPIPE_REFERENCE.iter().find(|(s, _)| *s == scene) {
        Some((_, why)) => (Impl::Softpipe, Some(why)),
        None => (Impl::Llvmpipe, None),
    }
}

/// The heat map's colour for a largest channel difference `d` (in 1/255):
/// 0 black, 1 dark blue, 2 blue, 3–8 yellow, > 8 red.
pub fn heat_colour(d: u8) -> [u8; 3] {
    match d {
        0 => [0, 0, 0],
        1 => [0, 0, 128],
        2 => [0, 0, 255],
        3..=8 => [255, 255, 0],
        _ => [255, 0, 0],
    }
}

/// The ramp as (label, colour) for the legend.
pub const HEAT_LEGEND: [(&str, u8); 5] = [("0", 0), ("1", 1), ("2", 2), ("3–8", 3), ("> 8", 9)];

/// Opaque picture of the per-pixel largest difference over all four channels (alpha included,
/// as `compare::compare` counts it), mapped through `heat_colour`.
pub fn heat_map(a: &Picture, b: &Picture) -> Result<Picture, String> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(format!(
            "size {}x{} vs {}x{}",
            a.width, a.height, b.width, b.height
        ));
    }
    let mut rgba = Vec::with_capacity(a.rgba.len());
    for (p, q) in a.rgba.chunks_exact(4).zip(b.rgba.chunks_exact(4)) {
        let d = (0..4).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0);
        rgba.extend_from_slice(&heat_colour(d));
        rgba.push(255);
    }
    Ok(Picture {
        width: a.width,
        height: a.height,
        rgba,
    })
}

/// Escapes text for HTML content and attribute values.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            _ => o.push(c),
        }
    }
    o
}

/// One line of Markdown inline text: escaped, `code` and **bold** marked up.
pub fn inline_md(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in s.split('`').enumerate() {
        if i % 2 == 1 {
            out += &format!("<code>{}</code>", esc(part));
            continue;
        }
        for (j, p) in esc(part).split("**").enumerate() {
            out += &if j % 2 == 1 {
                format!("<strong>{p}</strong>")
            } else {
                p.to_string()
            };
        }
    }
    out
}

/// The cells of a pipe-table row; `\|` is a literal bar inside a cell.
pub fn table_cells(line: &str) -> Vec<String> {
    let body = line.trim().trim_start_matches('|');
    let body = body
        .strip_suffix('|')
        .filter(|b| !b.ends_with('\\'))
        .unwrap_or(body);
    let mut cells = vec![String::new()];
    let mut chars = body.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => {
                cells.last_mut().expect("one cell").push('|');
                chars.next();
            }
            '|' => cells.push(String::new()),
            _ => cells.last_mut().expect("one cell").push(c),
        }
    }
    cells.into_iter().map(|c| c.trim().to_string()).collect()
}

fn is_separator(line: &str) -> bool {
    let cells = table_cells(line);
    !cells.is_empty()
        && cells
            .iter()
            .all(|c| !c.is_empty() && c.chars().all(|ch| matches!(ch, '-' | ':')))
}

/// The body of section `heading` (e.g. "## Stability matrix"): the lines after it up to the
/// next heading of the same or a higher level.
pub fn markdown_section(md: &str, heading: &str) -> Option<String> {
    let level = heading.chars().take_while(|&c| c == '#').count();
    let mut lines = md.lines().skip_while(|l| l.trim_end() != heading);
    lines.next()?;
    let body: Vec<&str> = lines
        .take_while(|l| {
            let h = l.chars().take_while(|&c| c == '#').count();
            !(h > 0 && h <= level && l[h..].starts_with(' '))
        })
        .collect();
    Some(body.join("\n"))
}

/// Markdown of headings, paragraphs and pipe tables (all tests/README.md sections and
/// glemu-chart's chart.md use) to HTML: a table is a header row, a separator row and body rows;
/// a `#`… heading becomes an h4; other runs of lines become paragraphs.
pub fn markdown_to_html(md: &str) -> String {
    let mut html = String::new();
    let lines: Vec<&str> = md.lines().collect();
    let mut i = 0;
    let mut para: Vec<&str> = Vec::new();
    let flush = |para: &mut Vec<&str>, html: &mut String| {
        if !para.is_empty() {
            *html += &format!("<p>{}</p>\n", inline_md(&para.join(" ")));
            para.clear();
        }
    };
    while i < lines.len() {
        let l = lines[i].trim();
        if l.starts_with('|') && lines.get(i + 1).is_some_and(|n| is_separator(n)) {
            flush(&mut para, &mut html);
            html += "<table class=\"md\">\n<thead><tr>";
            for c in table_cells(l) {
                html += &format!("<th>{}</th>", inline_md(&c));
            }
            html += "</tr></thead>\n<tbody>\n";
            i += 2;
            while i < lines.len() && lines[i].trim().starts_with('|') {
                html += "<tr>";
                for c in table_cells(lines[i]) {
                    html += &format!("<td>{}</td>", inline_md(&c));
                }
                html += "</tr>\n";
                i += 1;
            }
            html += "</tbody></table>\n";
            continue;
        }
        let level = l.chars().take_while(|&c| c == '#').count();
        if level > 0 && l[level..].starts_with(' ') {
            // Headings inside a section or file shown in the page: one level, below its h3s.
            flush(&mut para, &mut html);
            html += &format!("<h4>{}</h4>\n", inline_md(l[level..].trim()));
        } else if l.is_empty() {
            flush(&mut para, &mut html);
        } else {
            para.push(l);
        }
        i += 1;
    }
    flush(&mut para, &mut html);
    html
}

/// A JSON value (the subset glemu-bench writes is all of JSON but escapes beyond \" \\ \n).
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    Num(f64),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

impl Json {
    pub fn get(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Obj(kv) => kv.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }
    pub fn num(&self) -> Option<f64> {
        match self {
            Json::Num(x) => Some(*x),
            _ => None,
        }
    }
    pub fn str(&self) -> Option<&str> {
        match self {
            Json::Str(s) => Some(s),
            _ => None,
        }
    }
    pub fn arr(&self) -> &[Json] {
        match self {
            Json::Arr(v) => v,
            _ => &[],
        }
    }
}

pub fn parse_json(text: &str) -> Result<Json, String> {
    let mut p = JsonParser {
        s: text.as_bytes(),
        i: 0,
    };
    let v = p.value()?;
    p.ws();
    if p.i != p.s.len() {
        return Err(format!("trailing characters at byte {}", p.i));
    }
    Ok(v)
}

struct JsonParser<'a> {
    s: &'a [u8],
    i: usize,
}

impl JsonParser<'_> {
    fn ws(&mut self) {
        while self.s.get(self.i).is_some_and(|c| c.is_ascii_whitespace()) {
            self.i += 1;
        }
    }
    fn err<T>(&self, what: &str) -> Result<T, String> {
        Err(format!("JSON: {what} at byte {}", self.i))
    }
    fn eat(&mut self, word: &str) -> bool {
        let hit = self.s[self.i..].starts_with(word.as_bytes());
        self.i += if hit { word.len() } else { 0 };
        hit
    }
    fn value(&mut self) -> Result<Json, String> {
        self.ws();
        match self.s.get(self.i) {
            Some(b'{') => {
                self.i += 1;
                let mut kv = Vec::new();
                self.ws();
                if self.eat("}") {
                    return Ok(Json::Obj(kv));
                }
                loop {
                    self.ws();
                    let Json::Str(k) = self.value()? else {
                        return self.err("key expected");
                    };
                    self.ws();
                    if !self.eat(":") {
                        return self.err("':' expected");
                    }
                    kv.push((k, self.value()?));
                    self.ws();
                    if self.eat("}") {
                        return Ok(Json::Obj(kv));
                    }
                    if !self.eat(",") {
                        return self.err("',' or '}' expected");
                    }
                }
            }
            Some(b'[') => {
                self.i += 1;
                let mut v = Vec::new();
                self.ws();
                if self.eat("]") {
                    return Ok(Json::Arr(v));
                }
                loop {
                    v.push(self.value()?);
                    self.ws();
                    if self.eat("]") {
                        return Ok(Json::Arr(v));
                    }
                    if !self.eat(",") {
                        return self.err("',' or ']' expected");
                    }
                }
            }
            Some(b'"') => self.string(),
            Some(b'n') if self.eat("null") => Ok(Json::Null),
            Some(b't') if self.eat("true") => Ok(Json::Bool(true)),
            Some(b'f') if self.eat("false") => Ok(Json::Bool(false)),
            Some(c) if *c == b'-' || c.is_ascii_digit() => {
                let start = self.i;
                while self
                    .s
                    .get(self.i)
                    .is_some_and(|c| b"+-.eE".contains(c) || c.is_ascii_digit())
                {
                    self.i += 1;
                }
                let t = std::str::from_utf8(&self.s[start..self.i]).unwrap_or("");
                t.parse().map(Json::Num).or_else(|_| self.err("bad number"))
            }
            _ => self.err("value expected"),
        }
    }
    fn string(&mut self) -> Result<Json, String> {
        self.i += 1;
        let mut out = Vec::new();
        loop {
            match self.s.get(self.i) {
                None => return self.err("unterminated string"),
                Some(b'"') => break,
                Some(b'\\') => {
                    self.i += 1;
                    let c = match self.s.get(self.i) {
                        Some(b'n') => b'\n',
                        Some(b't') => b'\t',
                        Some(b'r') => b'\r',
                        Some(b'u') => {
                            let hex = self.s.get(self.i + 1..self.i + 5).unwrap_or(b"");
                            let cp = std::str::from_utf8(hex)
                                .ok()
                                .and_then(|h| u32::from_str_radix(h, 16).ok());
                            let ch = cp.and_then(char::from_u32).unwrap_or('\u{fffd}');
                            out.extend_from_slice(ch.to_string().as_bytes());
                            self.i += 5;
                            continue;
                        }
                        Some(&c) => c,
                        None => return self.err("unterminated escape"),
                    };
                    out.push(c);
                }
                Some(&c) => out.push(c),
            }
            self.i += 1;
        }
        self.i += 1;
        Ok(Json::Str(String::from_utf8_lossy(&out).into_owned()))
    }
}

/// An HTML table of one glemu-bench JSON file (target/bench/core.json): one row per scene,
/// size and implementation, with glemu's median over this row's median.
pub fn bench_table_html(json: &Json) -> Result<String, String> {
    let results = json.get("results").ok_or("no \"results\" array")?.arr();
    let ms = |r: &Json, k: &str| r.get(k).and_then(Json::num);
    let fmt = |x: Option<f64>| x.map_or("–".to_string(), |x| format!("{x:.2}"));
    let mut html = String::from(
        "<table class=\"bench\">\n<thead><tr><th>scene</th><th>size</th><th>implementation</th>\
         <th>GL_RENDERER</th><th>median ms</th><th>min ms</th><th>max ms</th>\
         <th>glemu / this</th></tr></thead>\n<tbody>\n",
    );
    for r in results {
        let scene = r.get("scene").and_then(Json::str).unwrap_or("?");
        let size = ms(r, "size").unwrap_or(0.0);
        let imp = r.get("impl").and_then(Json::str).unwrap_or("?");
        let glemu = results.iter().find(|g| {
            g.get("impl").and_then(Json::str) == Some("glemu")
                && g.get("scene").and_then(Json::str) == Some(scene)
                && ms(g, "size") == Some(size)
        });
        let ratio = match (glemu.and_then(|g| ms(g, "median_ms")), ms(r, "median_ms")) {
            (Some(g), Some(t)) if imp != "glemu" && t > 0.0 => format!("{:.2}×", g / t),
            _ => "–".into(),
        };
        let error = error_note(r);
        html += &format!(
            "<tr><td>{}</td><td>{size}²</td><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td><td>{}</td><td>{ratio}</td></tr>\n",
            esc(scene),
            esc(r.get("label").and_then(Json::str).unwrap_or(imp)),
            esc(r.get("renderer").and_then(Json::str).unwrap_or("")),
            error.unwrap_or_default(),
            fmt(ms(r, "median_ms")),
            fmt(ms(r, "min_ms")),
            fmt(ms(r, "max_ms")),
        );
    }
    html += "</tbody></table>\n";
    let n = |k: &str| {
        json.get(k)
            .and_then(Json::num)
            .map_or("?".into(), |x| x.to_string())
    };
    html += &format!(
        "<p>{} rounds × {} timed frames (+{} warm-up per round) per row; a ratio below 1 means glemu is faster.</p>\n",
        n("rounds"),
        n("frames_per_round"),
        n("warmup_per_round")
    );
    Ok(html)
}

/// An HTML table of a `glemu-startup` JSON file (`"kind":"process"`): one row per
/// implementation, whole-process median/min/max ms, its in-process frame and glemu's ratio.
pub fn process_table_html(json: &Json) -> Result<String, String> {
    let results = json.get("results").ok_or("no \"results\" array")?.arr();
    let ms = |r: &Json, k: &str| r.get(k).and_then(Json::num);
    let fmt = |x: Option<f64>| x.map_or("–".to_string(), |x| format!("{x:.1}"));
    let glemu = results
        .iter()
        .find(|r| r.get("impl").and_then(Json::str) == Some("glemu"))
        .and_then(|r| ms(r, "median_ms"));
    let mut html = String::from(
        "<table class=\"process\">\n<thead><tr><th>implementation</th><th>GL_RENDERER</th>\
         <th>whole process median ms</th><th>min ms</th><th>max ms</th>\
         <th>its one frame, in process, median ms</th><th>glemu / this</th></tr></thead>\n<tbody>\n",
    );
    for r in results {
        let imp = r.get("impl").and_then(Json::str).unwrap_or("?");
        let label = r.get("label").and_then(Json::str).unwrap_or(imp);
        let ratio = match (glemu, ms(r, "median_ms")) {
            (Some(g), Some(t)) if imp != "glemu" && imp != "baseline" && t > 0.0 => {
                format!("{:.2}×", g / t)
            }
            _ => "–".into(),
        };
        let error = error_note(r);
        html += &format!(
            "<tr><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{ratio}</td></tr>\n",
            esc(label),
            esc(r.get("renderer").and_then(Json::str).unwrap_or("")),
            error.unwrap_or_default(),
            fmt(ms(r, "median_ms")),
            fmt(ms(r, "min_ms")),
            fmt(ms(r, "max_ms")),
            fmt(ms(r, "frame_median_ms")),
        );
    }
    html += "</tbody></table>\n";
    let n = |k: &str| {
        json.get(k)
            .map(|v| match v {
                Json::Num(x) => x.to_string(),
                Json::Str(s) => esc(s),
                _ => "?".into(),
            })
            .unwrap_or_else(|| "?".into())
    };
    html += &format!(
        "<p>One <code>glemu-render</code> process per run drawing <code>{}</code> once at {}² (start, library load, context, one frame + glFinish, glReadPixels, exit), {} runs per row, order rotating; a ratio below 1 means glemu's process is faster.</p>\n",
        n("scene"),
        n("size"),
        n("runs")
    );
    Ok(html)
}

/// The table for any glemu-bench or glemu-startup JSON, chosen by its `"kind"`.
pub fn bench_json_html(json: &Json) -> Result<String, String> {
    match json.get("kind").and_then(Json::str) {
        Some("process") => process_table_html(json),
        _ => bench_table_html(json),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pipe_table_with_escaped_bars_and_code() {
        let md =
            "Intro line\nsecond.\n\n| a | b |\n|---|---|\n| `x` \\| y | **z** & <w> |\n\nafter";
        let h = markdown_to_html(md);
        assert!(h.starts_with("<p>Intro line second.</p>"), "{h}");
        assert!(h.contains("<th>a</th><th>b</th>"), "{h}");
        assert!(
            h.contains("<td><code>x</code> | y</td><td><strong>z</strong> &amp; &lt;w&gt;</td>"),
            "{h}"
        );
        assert_eq!(h.matches("<tr>").count(), 2);
        assert!(h.ends_with("<p>after</p>\n"), "{h}");
        let h = markdown_to_html("# Pareto `front`\ntext\n#not a heading");
        assert_eq!(
            h,
            "<h4>Pareto <code>front</code></h4>\n<p>text #not a heading</p>\n"
        );
    }

    #[test]
    fn section_stops_at_next_heading() {
        let md = "# T\n## A\na\n### sub\nb\n## B\nc";
        assert_eq!(
            markdown_section(md, "## A").as_deref(),
            Some("a\n### sub\nb")
        );
        assert_eq!(markdown_section(md, "## C"), None);
    }

    #[test]
    fn json_of_glemu_bench_shape() {
        let j = parse_json(
            r#"{"rounds":3,"results":[{"scene":"s","size":64,"impl":"glemu","median_ms":2.0,"error":null},
               {"scene":"s","size":64,"impl":"llvmpipe2","median_ms":4.0,"renderer":"a\"b","error":"x"}]}"#,
        )
        .unwrap();
        assert_eq!(j.get("rounds").and_then(Json::num), Some(3.0));
        assert_eq!(
            j.get("results").unwrap().arr()[1]
                .get("renderer")
                .and_then(Json::str),
            Some("a\"b")
        );
        let h = bench_table_html(&j).unwrap();
        assert!(h.contains("<td>0.50×</td>"), "{h}");
        assert!(h.contains("error: x"), "{h}");
        assert!(parse_json("{\"a\":1,}").is_err());
    }

    #[test]
    fn json_of_glemu_startup_shape() {
        let j = parse_json(
            r#"{"kind":"process","scene":"lit_smooth","size":256,"runs":3,"results":[
               {"impl":"glemu","label":"glemu","median_ms":20.0,"min_ms":19.0,"max_ms":25.0,"frame_median_ms":2.0,"error":null},
               {"impl":"llvmpipe2","label":"llvmpipe LP_NUM_THREADS=2","median_ms":80.0,"error":null},
               {"impl":"baseline","label":"baseline","median_ms":2.0,"error":null}]}"#,
        )
        .unwrap();
        let h = bench_json_html(&j).unwrap();
        assert!(h.starts_with("<table class=\"process\">"), "{h}");
        assert!(h.contains("<td>llvmpipe LP_NUM_THREADS=2</td>"), "{h}");
        assert!(h.contains("<td>0.25×</td>"), "{h}");
        assert_eq!(
            h.matches("×</td>").count(),
            1,
            "no ratio for glemu or the baseline: {h}"
        );
        assert!(h.contains("<code>lit_smooth</code> once at 256²"), "{h}");
    }

    #[test]
    fn heat_ramp() {
        let a = Picture {
            width: 5,
            height: 1,
            rgba: vec![10; 20],
        };
        let mut b = a.clone();
        for (k, d) in [0u8, 1, 2, 8, 9].iter().enumerate() {
            b.rgba[4 * k + 3] += d; // alpha counts too
        }
        let h = heat_map(&a, &b).unwrap();
        let got: Vec<[u8; 4]> = (0..5).map(|x| h.pixel(x, 0)).collect();
        assert_eq!(
            got,
            [
                [0, 0, 0, 255],
                [0, 0, 128, 255],
                [0, 0, 255, 255],
                [255, 255, 0, 255],
                [255, 0, 0, 255]
            ]
        );
    }
}

/// A row's `error` field as an HTML note (` <em>error: …</em>`), if it has one.
fn error_note(r: &Json) -> Option<String> {
    r.get("error").and_then(Json::str).map(|e| format!(" <em>error: {}</em>", esc(e)))
}
