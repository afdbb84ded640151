//! The persistent landmark tree against a plain `Vec<Option<_>>` model (docs/estimators.md#particle-weights-and-resampling).

mod proptest_seed;

use proptest::prelude::*;
use swarmslam_estimators::slam::{LandmarkMap, Positioned};

#[derive(Clone, Debug, PartialEq)]
struct Item {
    p: [f64; 2],
    tag: u32,
}

impl Positioned for Item {
    fn position(&self) -> [f64; 2] {
        self.p
    }
}

#[derive(Clone, Debug)]
enum Op {
    Insert(usize, f64, f64),
    Push(f64, f64),
    Remove(usize),
    Update(usize, f64),
    /// Clone the current map (and model) into the snapshot list.
    Snapshot,
    /// Continue from a clone of snapshot k (mod len).
    Restore(usize),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        4 => (0usize..700, -100.0f64..100.0, -100.0f64..100.0).prop_map(|(s, x, y)| Op::Insert(s, x, y)),
        4 => (-100.0f64..100.0, -100.0f64..100.0).prop_map(|(x, y)| Op::Push(x, y)),
        2 => (0usize..700).prop_map(Op::Remove),
        4 => (0usize..700, -5.0f64..5.0).prop_map(|(s, d)| Op::Update(s, d)),
        1 => Just(Op::Snapshot),
        1 => (0usize..8).prop_map(Op::Restore),
    ]
}

fn check(map: &LandmarkMap<Item>, model: &[Option<Item>]) -> Result<(), TestCaseError> {
    prop_assert_eq!(map.len(), model.iter().flatten().count());
    prop_assert_eq!(map.next_slot(), model.len());
    for (s, m) in model.iter().enumerate() {
        prop_assert_eq!(map.get(s), m.as_ref());
    }
    prop_assert_eq!(map.get(model.len() + 3), None);
    let it: Vec<(usize, Item)> = map.iter().map(|(s, v)| (s, v.clone())).collect();
    let expect: Vec<(usize, Item)> = model
        .iter()
        .enumerate()
        .filter_map(|(s, m)| m.clone().map(|m| (s, m)))
        .collect();
    prop_assert_eq!(&it, &expect);
    let mut fe = Vec::new();
    map.for_each(|s, v| fe.push((s, v.clone())));
    prop_assert_eq!(&fe, &expect);
    for (c, r) in [
        ([0.0, 0.0], 30.0),
        ([50.0, -20.0], 45.0),
        ([-80.0, 80.0], 10.0),
    ] {
        let mut got = Vec::new();
        map.for_each_within(c, r, |s, _| got.push(s));
        let want: Vec<usize> = expect
            .iter()
            .filter(|(_, v)| (v.p[0] - c[0]).hypot(v.p[1] - c[1]) <= r)
            .map(|(s, _)| *s)
            .collect();
        prop_assert_eq!(got, want);
    }
    Ok(())
}

proptest! {
    #![proptest_config(proptest_seed::config(96))]

    #[test]
    fn persistent_map_matches_a_vec_model_and_snapshots_never_change(ops in proptest::collection::vec(op(), 1..120)) {
        let mut map = LandmarkMap::new();
        let mut model: Vec<Option<Item>> = Vec::new();
        let mut snaps: Vec<(LandmarkMap<Item>, Vec<Option<Item>>)> = Vec::new();
        for (tag, o) in ops.into_iter().enumerate() {
            let tag = tag as u32;
            match o {
                Op::Insert(s, x, y) => {
                    let item = Item { p: [x, y], tag };
                    if model.len() <= s {
                        model.resize(s + 1, None);
                    }
                    let old = model[s].replace(item.clone());
                    prop_assert_eq!(map.insert(s, item), old);
                }
                Op::Push(x, y) => {
                    let item = Item { p: [x, y], tag };
                    model.push(Some(item.clone()));
                    prop_assert_eq!(map.push(item), model.len() - 1);
                }
                Op::Remove(s) => {
                    let old = model.get_mut(s).and_then(Option::take);
                    prop_assert_eq!(map.remove(s), old);
                }
                Op::Update(s, d) => {
                    let r = map.update(s, |v| { v.p[0] += d; v.tag });
                    let m = model.get_mut(s).and_then(Option::as_mut).map(|v| { v.p[0] += d; v.tag });
                    prop_assert_eq!(r, m);
                }
                Op::Snapshot => snaps.push((map.clone(), model.clone())),
                Op::Restore(k) => {
                    if !snaps.is_empty() {
                        let (m, v) = &snaps[k % snaps.len()];
                        map = m.clone();
                        model = v.clone();
                    }
                }
            }
            check(&map, &model)?;
        }
        for (m, v) in &snaps {
            check(m, v)?;
        }
    }
}

#[test]
fn an_update_after_cloning_copies_only_one_path() {
    // 10 000 slots at B = 8 need 5 levels; the clone shares everything but the written path, so
    // the two maps still agree everywhere except the written slot.
    let mut a = LandmarkMap::new();
    for k in 0..10_000 {
        a.push(Item {
            p: [k as f64, 0.0],
            tag: k,
        });
    }
    let mut b = a.clone();
    assert!(a.shares_root_with(&b));
    b.update(9_999, |v| v.tag = 0);
    assert!(!a.shares_root_with(&b));
    assert_eq!(a.get(9_999).unwrap().tag, 9_999);
    assert_eq!(b.get(9_999).unwrap().tag, 0);
    assert!((0..9_999).all(|k| a.get(k) == b.get(k)));
}
