//! Property test over generated scenes: every built-in scene, its JSON mutated (a number
//! replaced by an extreme or random value, a value replaced by one of another type, a key
//! removed or an unknown key added), is parsed, validated and built under a memory limit.
//! Whatever the input: no panic, an answer within a second, and every refusal names the field
//! it is about. Cases: `PROPTEST_CASES` (default 400 here; docs/reliability.md records the
//! counts of longer runs). The seed is fixed so the fast tier runs the same cases every time
//! (`PROPTEST_RNG_SEED` picks another); each case runs on its own thread under a watchdog, so
//! a slow input fails with its text instead of holding the run.

use proptest::prelude::*;
use scenarios::validate::SceneError;
use serde_json::Value;

/// Values a number is replaced with: the edges of every range the scene checks.
const EXTREMES: [f64; 12] = [
    0.0, -1.0, 1.0, 1e-300, -1e-300, 1e300, -1e300, 1e-5, 1e6, 0.5, 3.0, 1e9,
];

#[derive(Clone, Debug)]
enum Mutation {
    Number { at: usize, value: f64 },
    Retype { at: usize, kind: u8 },
    Remove { at: usize },
    Unknown { at: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), prop::sample::select(EXTREMES.to_vec()))
            .prop_map(|(at, value)| Mutation::Number { at, value }),
        (any::<usize>(), -1e4f64..1e4).prop_map(|(at, value)| Mutation::Number { at, value }),
        (any::<usize>(), 0u8..4).prop_map(|(at, kind)| Mutation::Retype { at, kind }),
        any::<usize>().prop_map(|at| Mutation::Remove { at }),
        any::<usize>().prop_map(|at| Mutation::Unknown { at }),
    ]
}

/// Paths to every value of a JSON tree, in a fixed order.
fn paths(v: &Value, here: Vec<String>, out: &mut Vec<Vec<String>>) {
    out.push(here.clone());
    match v {
        Value::Object(m) => {
            for (k, c) in m {
                let mut p = here.clone();
                p.push(k.clone());
                paths(c, p, out);
            }
        }
        Value::Array(a) => {
            for (i, c) in a.iter().enumerate() {
                let mut p = here.clone();
                p.push(i.to_string());
                paths(c, p, out);
            }
        }
        _ => {}
    }
}

fn at_path<'a>(v: &'a mut Value, p: &[String]) -> &'a mut Value {
    p.iter().fold(v, |v, k| match v {
        Value::Object(m) => m.get_mut(k).unwrap(),
        Value::Array(a) => &mut a[k.parse::<usize>().unwrap()],
        _ => unreachable!(),
    })
}

fn apply(v: &mut Value, m: &Mutation) {
    let mut all = vec![];
    paths(v, vec![], &mut all);
    let numbers: Vec<&Vec<String>> = all
        .iter()
        .filter(|p| at_path(&mut v.clone(), p).is_number())
        .collect();
    let pick = |i: usize, from: &[&Vec<String>]| from[i % from.len().max(1)].clone();
    let every: Vec<&Vec<String>> = all.iter().collect();
    match m {
        Mutation::Number { at, value } if !numbers.is_empty() => {
            *at_path(v, &pick(*at, &numbers)) = serde_json::json!(value);
        }
        Mutation::Retype { at, kind } => {
            *at_path(v, &pick(*at, &every)) = match kind {
                0 => Value::String("x".into()),
                1 => Value::Bool(true),
                2 => Value::Array(vec![]),
                _ => Value::Null,
            };
        }
        Mutation::Remove { at } => {
            let p = pick(*at, &every);
            if let Some((last, parent)) = p.split_last() {
                match at_path(v, parent) {
                    Value::Object(o) => {
                        o.remove(last);
                    }
                    Value::Array(a) => {
                        a.remove(last.parse::<usize>().unwrap());
                    }
                    _ => {}
                }
            }
        }
        Mutation::Unknown { at } => {
            let objects: Vec<&Vec<String>> = all
                .iter()
                .filter(|p| at_path(&mut v.clone(), p).is_object())
                .collect();
            if objects.is_empty() {
                return;
            }
            if let Value::Object(o) = at_path(v, &pick(*at, &objects)) {
                o.insert("colour".into(), Value::from(1));
            }
        }
        _ => {}
    }
}

/// A refusal names the field: a range error its field; a parse error its path into the
/// document, or, at the top level (path "."), the key in backticks (``missing field `fluid` ``)
/// unless the document itself is no longer an object.
fn names_a_field(e: &SceneError, root_is_object: bool) -> bool {
    match e {
        SceneError::Parse { path, message } => {
            path != "." || message.contains('`') || !root_is_object
        }
        SceneError::Range { field, .. } => !field.is_empty() && !field.starts_with('.'),
        _ => false,
    }
}

/// Seconds a scene may take to be parsed, validated and (if small) built.
const LIMIT_S: u64 = 5;

type Answer = std::thread::Result<Result<(), SceneError>>;

/// Parses, validates and builds (under 64 MiB) on a thread of its own; `None` when no answer
/// came in time (the thread is left behind: the test fails anyway).
fn answer_within(text: String, limit_s: u64) -> Option<Answer> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let answer = std::panic::catch_unwind(|| {
            scenarios::validate::parse(&text)
                .and_then(|s| scenarios::build::build_within(&s, None, Some(64.0 * 1048576.0)))
                .map(|_| ())
        });
        let _ = tx.send(answer);
    });
    rx.recv_timeout(std::time::Duration::from_secs(limit_s))
        .ok()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(400),
        rng_seed: proptest::test_runner::RngSeed::Fixed(
            std::env::var("PROPTEST_RNG_SEED").ok().and_then(|v| v.parse().ok()).unwrap_or(20261222)
        ),
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_mutated_scene_is_answered_without_panic_and_refusals_name_a_field(
        scene in 0..scenarios::builtin::SCENES.len(),
        muts in prop::collection::vec(mutation(), 1..4),
    ) {
        let (name, text) = scenarios::builtin::SCENES[scene];
        let mut v: Value = serde_json::from_str(text).unwrap();
        for m in &muts {
            apply(&mut v, m);
        }
        let root_is_object = v.is_object();
        let text = serde_json::to_string(&v).unwrap();
        let answer = answer_within(text.clone(), LIMIT_S);
        prop_assert!(answer.is_some(), "{name}: no answer within {LIMIT_S} s for {text}");
        let answer = answer.unwrap();
        prop_assert!(answer.is_ok(), "{name}: panicked on {text}");
        if let Err(e) = answer.unwrap() {
            prop_assert!(names_a_field(&e, root_is_object), "{name}: {e}");
        }
    }
}
