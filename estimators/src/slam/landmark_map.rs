//! A persistent (copy-on-write) balanced tree of landmarks, shared between particles (docs/estimators.md#particle-weights-and-resampling).
//!
//! Montemerlo et al. (AAAI 2002; thesis 2003) keep each particle's map as a balanced tree whose
//! nodes are shared between particles: a particle holds only a root, resampling copies roots, and
//! an update copies only the path from the root to the changed leaf. This module implements that
//! tree as a complete [`BRANCHING`]-ary trie over the slot index (a persistent vector, as in
//! Clojure's `PersistentVector`):
//!
//! * slot `k` lives in leaf `k / B`, and its path is the base-`B` digits of `k`, so the tree is
//!   balanced by construction with height `⌈log_B M⌉`;
//! * nodes are `Arc`-shared; a write goes through [`Arc::make_mut`], which copies a node only when
//!   another particle still shares it and mutates it in place otherwise;
//! * cloning a [`LandmarkMap`] is `O(1)` (one reference-count increment), a read is `O(log M)`, and
//!   a write copies at most `⌈log_B M⌉` nodes of `B` entries.
//!
//! Every node also stores the axis-aligned bounding box of the positions below it, so
//! [`LandmarkMap::for_each_within`] visits only the subtrees that can hold landmarks within a given
//! radius (the range pre-filter of docs/estimators.md#data-association's `ml` association). Slots are allocated in the order
//! landmarks are first seen, which is spatially coherent along a trajectory, so these boxes stay
//! tight. Removing a slot leaves a hole (`None`); slots are never renumbered.
//!
//! Decision: `B = 8`. A write then costs about `log_8 M` node copies of 8 entries (5 at
//! M = 10 000); binary trees copy 14 nodes there, wider nodes copy more entries per level.

use std::fmt;
use std::sync::Arc;
use swarmslam_core::Real;

/// Branching factor of inner nodes and number of slots per leaf.
pub const BRANCHING: usize = 8;
const BITS: u32 = BRANCHING.trailing_zeros();
const MASK: usize = BRANCHING - 1;

/// A value stored in a [`LandmarkMap`]: it has a world position (metres), used for the subtree
/// bounding boxes of range queries.
pub trait Positioned: Clone {
    /// World position `(x, y)`, metres.
    fn position(&self) -> [Real; 2];
}

/// Axis-aligned bounding box; empty when `min > max`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct BBox {
    min: [Real; 2],
    max: [Real; 2],
}

impl BBox {
    const EMPTY: BBox = BBox {
        min: [Real::INFINITY; 2],
        max: [Real::NEG_INFINITY; 2],
    };

    fn include(&mut self, p: [Real; 2]) {
        self.union(&BBox { min: p, max: p });
    }

    fn union(&mut self, o: &BBox) {
        for k in 0..2 {
            self.min[k] = self.min[k].min(o.min[k]);
            self.max[k] = self.max[k].max(o.max[k]);
        }
    }

    /// Squared distance from `p` to the box; `+∞` for an empty box. NaN positions never enter a
    /// box (`min`/`max` ignore NaN), so a NaN landmark is only reachable through slot access.
    fn dist2(&self, p: [Real; 2]) -> Real {
        if self.min[0] > self.max[0] {
            return Real::INFINITY;
        }
        let mut d2 = 0.0;
        for ((lo, hi), x) in self.min.iter().zip(&self.max).zip(&p) {
            let d = (lo - x).max(x - hi).max(0.0);
            d2 += d * d;
        }
        d2
    }
}

#[derive(Clone)]
enum Node<T> {
    Leaf {
        items: [Option<T>; BRANCHING],
        bbox: BBox,
    },
    Inner {
        children: [Option<Arc<Node<T>>>; BRANCHING],
        bbox: BBox,
    },
}

impl<T: Positioned> Node<T> {
    fn empty(level: u32) -> Self {
        if level == 0 {
            Node::Leaf {
                items: std::array::from_fn(|_| None),
                bbox: BBox::EMPTY,
            }
        } else {
            Node::Inner {
                children: std::array::from_fn(|_| None),
                bbox: BBox::EMPTY,
            }
        }
    }

    fn bbox(&self) -> &BBox {
        match self {
            Node::Leaf { bbox, .. } | Node::Inner { bbox, .. } => bbox,
        }
    }

    fn recompute_bbox(&mut self) {
        match self {
            Node::Leaf { items, bbox } => {
                *bbox = BBox::EMPTY;
                for it in items.iter().flatten() {
                    bbox.include(it.position());
                }
            }
            Node::Inner { children, bbox } => {
                *bbox = BBox::EMPTY;
                for c in children.iter().flatten() {
                    bbox.union(c.bbox());
                }
            }
        }
    }
}

/// Sets slot `slot` below `node` (at `level`, 0 = leaf) to `value` and returns the old value.
fn set_rec<T: Positioned>(
    node: &mut Arc<Node<T>>,
    level: u32,
    slot: usize,
    value: Option<T>,
) -> Option<T> {
    let n = Arc::make_mut(node);
    let old = match n {
        Node::Leaf { items, .. } => std::mem::replace(&mut items[slot & MASK], value),
        Node::Inner { children, .. } => {
            let i = (slot >> (BITS * level)) & MASK;
            let child = children[i].get_or_insert_with(|| Arc::new(Node::empty(level - 1)));
            set_rec(child, level - 1, slot, value)
        }
    };
    n.recompute_bbox();
    old
}

/// Applies `f` to the (present) value in `slot` below `node`.
fn update_rec<T: Positioned, R>(
    node: &mut Arc<Node<T>>,
    level: u32,
    slot: usize,
    f: impl FnOnce(&mut T) -> R,
) -> Option<R> {
    let n = Arc::make_mut(node);
    let r = match n {
        Node::Leaf { items, .. } => items[slot & MASK].as_mut().map(f),
        Node::Inner { children, .. } => {
            let i = (slot >> (BITS * level)) & MASK;
            update_rec(children[i].as_mut()?, level - 1, slot, f)
        }
    };
    n.recompute_bbox();
    r
}

fn within_rec<T: Positioned>(
    node: &Node<T>,
    level: u32,
    base: usize,
    centre: [Real; 2],
    r2: Real,
    f: &mut impl FnMut(usize, &T),
) {
    if node.bbox().dist2(centre) > r2 {
        return;
    }
    match node {
        Node::Leaf { items, .. } => {
            for (k, it) in items.iter().enumerate() {
                if let Some(it) = it {
                    let p = it.position();
                    let (dx, dy) = (p[0] - centre[0], p[1] - centre[1]);
                    if dx * dx + dy * dy <= r2 {
                        f(base + k, it);
                    }
                }
            }
        }
        Node::Inner { children, .. } => {
            for (k, c) in children.iter().enumerate() {
                if let Some(c) = c {
                    let b = base + (k << (BITS * level));
                    within_rec(c, level - 1, b, centre, r2, f);
                }
            }
        }
    }
}

fn for_each_rec<T: Positioned>(
    node: &Node<T>,
    level: u32,
    base: usize,
    f: &mut impl FnMut(usize, &T),
) {
    match node {
        Node::Leaf { items, .. } => {
            for (k, it) in items.iter().enumerate() {
                if let Some(it) = it {
                    f(base + k, it);
                }
            }
        }
        Node::Inner { children, .. } => {
            for (k, c) in children.iter().enumerate() {
                if let Some(c) = c {
                    for_each_rec(c, level - 1, base + (k << (BITS * level)), f);
                }
            }
        }
    }
}

/// A persistent map `slot → T` over dense slot indices, sharing structure between clones.
///
/// See the module documentation for the structure and costs. Cloning is `O(1)`; clones are
/// independent values (a write to one never shows in another).
#[derive(Clone)]
pub struct LandmarkMap<T> {
    root: Option<Arc<Node<T>>>,
    /// Height of the root: 0 = the root is a leaf.
    height: u32,
    /// One past the highest slot ever set (the next slot [`LandmarkMap::push`] uses).
    slots: usize,
    /// Number of present values.
    len: usize,
}

impl<T> Default for LandmarkMap<T> {
    fn default() -> Self {
        Self {
            root: None,
            height: 0,
            slots: 0,
            len: 0,
        }
    }
}

impl<T: Positioned> fmt::Debug for LandmarkMap<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LandmarkMap")
            .field("len", &self.len)
            .field("slots", &self.slots)
            .field("height", &self.height)
            .finish()
    }
}

impl<T: Positioned> LandmarkMap<T> {
    /// An empty map.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of present values.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True if no value is present.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// One past the highest slot ever set: the slot [`Self::push`] will use.
    pub fn next_slot(&self) -> usize {
        self.slots
    }

    /// The value in `slot`, if present. `O(log M)`.
    pub fn get(&self, slot: usize) -> Option<&T> {
        if slot >= self.slots {
            return None;
        }
        let mut node = self.root.as_deref()?;
        let mut level = self.height;
        loop {
            match node {
                Node::Leaf { items, .. } => return items[slot & MASK].as_ref(),
                Node::Inner { children, .. } => {
                    node = children[(slot >> (BITS * level)) & MASK].as_deref()?;
                    level -= 1;
                }
            }
        }
    }

    /// True if `slot` holds a value.
    pub fn contains(&self, slot: usize) -> bool {
        self.get(slot).is_some()
    }

    /// Sets `slot` to `value` and returns the previous value. Copies the shared part of the path.
    pub fn insert(&mut self, slot: usize, value: T) -> Option<T> {
        self.grow_to(slot);
        let h = self.height;
        let root = self.root.get_or_insert_with(|| Arc::new(Node::empty(h)));
        let old = set_rec(root, h, slot, Some(value));
        if old.is_none() {
            self.len += 1;
        }
        self.slots = self.slots.max(slot + 1);
        old
    }

    /// Appends `value` in slot [`Self::next_slot`] and returns that slot.
    pub fn push(&mut self, value: T) -> usize {
        let slot = self.slots;
        self.insert(slot, value);
        slot
    }

    /// Removes the value in `slot` (leaving a hole) and returns it.
    pub fn remove(&mut self, slot: usize) -> Option<T> {
        if !self.contains(slot) {
            return None;
        }
        let h = self.height;
        let root = self.root.as_mut()?;
        let old = set_rec(root, h, slot, None);
        if old.is_some() {
            self.len -= 1;
        }
        old
    }

    /// Applies `f` to the value in `slot`, if present, and returns its result. Copies the shared
    /// part of the path only when the slot is present.
    pub fn update<R>(&mut self, slot: usize, f: impl FnOnce(&mut T) -> R) -> Option<R> {
        if !self.contains(slot) {
            return None;
        }
        let h = self.height;
        update_rec(self.root.as_mut()?, h, slot, f)
    }

    /// Calls `f(slot, value)` for every present value, in increasing slot order.
    pub fn for_each(&self, mut f: impl FnMut(usize, &T)) {
        if let Some(r) = &self.root {
            for_each_rec(r, self.height, 0, &mut f);
        }
    }

    /// Calls `f(slot, value)` for every value whose position lies within `radius` (metres) of
    /// `centre`, in increasing slot order. Subtrees whose bounding box is farther away are skipped.
    pub fn for_each_within(&self, centre: [Real; 2], radius: Real, mut f: impl FnMut(usize, &T)) {
        if let Some(r) = &self.root {
            within_rec(r, self.height, 0, centre, radius * radius, &mut f);
        }
    }

    /// Iterator over `(slot, &value)` in increasing slot order (`O(log M)` per slot).
    pub fn iter(&self) -> impl Iterator<Item = (usize, &T)> + '_ {
        (0..self.slots).filter_map(|s| self.get(s).map(|v| (s, v)))
    }

    /// True if both maps share the same root node (no copy has happened between them).
    pub fn shares_root_with(&self, other: &Self) -> bool {
        match (&self.root, &other.root) {
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            (None, None) => true,
            _ => false,
        }
    }

    /// Adds levels above the root until `slot` fits.
    fn grow_to(&mut self, slot: usize) {
        while slot >> (BITS * (self.height + 1)) != 0 {
            if let Some(old) = self.root.take() {
                let mut children: [Option<Arc<Node<T>>>; BRANCHING] = std::array::from_fn(|_| None);
                let bbox = *old.bbox();
                children[0] = Some(old);
                self.root = Some(Arc::new(Node::Inner { children, bbox }));
            }
            self.height += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Debug, PartialEq)]
    struct P([Real; 2]);
    impl Positioned for P {
        fn position(&self) -> [Real; 2] {
            self.0
        }
    }

    #[test]
    fn clones_are_independent_and_share_until_written() {
        let mut a = LandmarkMap::new();
        for k in 0..100 {
            a.push(P([k as Real, 0.0]));
        }
        let mut b = a.clone();
        assert!(a.shares_root_with(&b));
        b.update(42, |p| p.0[1] = 5.0);
        assert!(!a.shares_root_with(&b));
        assert_eq!(a.get(42), Some(&P([42.0, 0.0])));
        assert_eq!(b.get(42), Some(&P([42.0, 5.0])));
        assert_eq!(b.remove(3), Some(P([3.0, 0.0])));
        assert_eq!((a.len(), b.len()), (100, 99));
        let mut seen = Vec::new();
        b.for_each_within([42.0, 4.0], 1.5, |s, _| seen.push(s));
        assert_eq!(seen, vec![42]);
    }
}
