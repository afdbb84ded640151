//! An `amcl` filter update (motion, likelihood-field weighting, KLD resampling, clustering)
//! allocates nothing once its buffers have grown (the house rule for hot loops), checked with a
//! counting global allocator on the `amcl/500x60` bench's setup.
//!
//! This binary holds a single test: the allocator counts only on the thread that asked for it.

mod mcl_support;

use swarmslam_testkit::alloc::{Counting, count_allocations};

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn amcl_updates_allocate_nothing_after_warm_up() {
    let (mut est, frames) = mcl_support::amcl_500x60(40);
    for f in &frames[..20] {
        est.step(f);
    }
    let (count, ()) = count_allocations(&[], || {
        for f in &frames[20..] {
            est.step(f);
        }
    });
    assert_eq!(count, 0, "allocations in 20 filter updates");
}
