//! Scripted input (GLEMU_GLUT_KEYS): events delivered between frames.
//!
//! Syntax: groups separated by `|`; group k is delivered after frame k has been displayed
//! (before frame k+1). Within a group, events are separated by whitespace or commas:
//! - a single character: that key (keyboard callback, then keyboard-up); `#N` is the key
//!   with code N (`#27` is Escape); names: `esc`, `space`, `enter` (13), `tab`, `backspace`
//!   (8), `delete` (127), `pipe` (`|`), `comma` (`,`);
//! - special keys: `F1`…`F12`, `left`, `right`, `up`, `down`, `pageup`, `pagedown`, `home`,
//!   `end`, `insert` (special callback, then special-up);
//! - modifiers before a key: `shift+a`, `ctrl+F1`, `alt+x` (glutGetModifiers reports them);
//! - mouse: `press:BUTTON:X:Y`, `release:BUTTON:X:Y`, `click:BUTTON:X:Y` (press and
//!   release) with BUTTON `left`, `middle`, `right` or a number; `move:X:Y` (motion callback
//!   while a button is held, passive motion otherwise); keys report the last mouse position;
//! - `window:N`: later events go to window N (default: the first window).

use std::ffi::c_int;

pub const SHIFT: c_int = 1;
pub const CTRL: c_int = 2;
pub const ALT: c_int = 4;

#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    Key {
        key: u8,
        modifiers: c_int,
    },
    Special {
        key: c_int,
        modifiers: c_int,
    },
    Mouse {
        button: c_int,
        down: bool,
        x: c_int,
        y: c_int,
    },
    Move {
        x: c_int,
        y: c_int,
    },
    Window(c_int),
}

fn special_code(name: &str) -> Option<c_int> {
    let lower = name.to_ascii_lowercase();
    if let Some(n) = lower.strip_prefix('f') {
        if let Ok(k) = n.parse::<c_int>() {
            if (1..=12).contains(&k) {
                return Some(k);
            }
        }
    }
    Some(match lower.as_str() {
        "left" => 100,
        "up" => 101,
        "right" => 102,
        "down" => 103,
        "pageup" => 104,
        "pagedown" => 105,
        "home" => 106,
        "end" => 107,
        "insert" => 108,
        _ => return None,
    })
}

fn key_code(name: &str) -> Option<u8> {
    let mut chars = name.chars();
    if let (Some(c), None) = (chars.next(), chars.next()) {
        return u8::try_from(c as u32).ok();
    }
    if let Some(n) = name.strip_prefix('#') {
        return n.parse::<u8>().ok();
    }
    Some(match name.to_ascii_lowercase().as_str() {
        "esc" | "escape" => 27,
        "space" => b' ',
        "enter" | "return" => 13,
        "tab" => 9,
        "backspace" => 8,
        "delete" | "del" => 127,
        "pipe" => b'|',
        "comma" => b',',
        _ => return None,
    })
}

fn button(name: &str) -> Option<c_int> {
    match name {
        "left" => Some(0),
        "middle" => Some(1),
        "right" => Some(2),
        n => n.parse().ok(),
    }
}

fn parse_event(tok: &str) -> Result<Vec<Event>, String> {
    let bad = || format!("GLEMU_GLUT_KEYS: cannot read `{tok}`");
    let num = |s: &str| s.parse::<c_int>().map_err(|_| bad());
    let parts: Vec<&str> = tok.split(':').collect();
    match parts.as_slice() {
        [kind @ ("press" | "release" | "click"), b, x, y] => {
            let (button, x, y) = (button(b).ok_or_else(bad)?, num(x)?, num(y)?);
            let ev = |down| Event::Mouse { button, down, x, y };
            Ok(match *kind {
                "press" => vec![ev(true)],
                "release" => vec![ev(false)],
                _ => vec![ev(true), ev(false)],
            })
        }
        ["move", x, y] => Ok(vec![Event::Move {
            x: num(x)?,
            y: num(y)?,
        }]),
        ["window", n] => Ok(vec![Event::Window(num(n)?)]),
        [_] => {
            // Modifiers: `shift+a`; a lone `+` is the plus key.
            let mut modifiers = 0;
            let mut rest = tok;
            while let Some((m, tail)) = rest.split_once('+') {
                if tail.is_empty() {
                    break;
                }
                modifiers |= match m.to_ascii_lowercase().as_str() {
                    "shift" => SHIFT,
                    "ctrl" | "control" => CTRL,
                    "alt" => ALT,
                    _ => return Err(bad()),
                };
                rest = tail;
            }
            if let Some(key) = special_code(rest).filter(|_| rest.len() > 1) {
                Ok(vec![Event::Special { key, modifiers }])
            } else if let Some(key) = key_code(rest) {
                Ok(vec![Event::Key { key, modifiers }])
            } else {
                Err(bad())
            }
        }
        _ => Err(bad()),
    }
}

/// Parses the whole script into groups (one per gap between frames).
pub fn parse(script: &str) -> Result<Vec<Vec<Event>>, String> {
    if script.trim().is_empty() {
        return Ok(Vec::new());
    }
    script
        .split('|')
        .map(|group| {
            let mut events = Vec::new();
            for tok in group.split(|c: char| c.is_whitespace() || c == ',') {
                if !tok.is_empty() {
                    events.extend(parse_event(tok)?);
                }
            }
            Ok(events)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_specials_mouse_and_groups() {
        let g =
            parse("a esc #32 shift+F1 | left, click:right:10:20 move:3:4 | window:2 +").unwrap();
        assert_eq!(g.len(), 3);
        assert_eq!(
            g[0],
            vec![
                Event::Key {
                    key: b'a',
                    modifiers: 0
                },
                Event::Key {
                    key: 27,
                    modifiers: 0
                },
                Event::Key {
                    key: 32,
                    modifiers: 0
                },
                Event::Special {
                    key: 1,
                    modifiers: SHIFT
                },
            ]
        );
        assert_eq!(
            g[1],
            vec![
                Event::Special {
                    key: 100,
                    modifiers: 0
                },
                Event::Mouse {
                    button: 2,
                    down: true,
                    x: 10,
                    y: 20
                },
                Event::Mouse {
                    button: 2,
                    down: false,
                    x: 10,
                    y: 20
                },
                Event::Move { x: 3, y: 4 },
            ]
        );
        assert_eq!(
            g[2],
            vec![
                Event::Window(2),
                Event::Key {
                    key: b'+',
                    modifiers: 0
                }
            ]
        );
        // Single letters stay keys even where a special name starts with them.
        assert_eq!(
            parse("f").unwrap()[0],
            vec![Event::Key {
                key: b'f',
                modifiers: 0
            }]
        );
    }

    #[test]
    fn errors_are_reported() {
        assert!(parse("bogus").is_err());
        assert!(parse("click:left:x:1").is_err());
        assert!(parse("meta+a").is_err());
        assert!(parse("").unwrap().is_empty());
    }
}
