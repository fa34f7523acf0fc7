//! Renders on a pool the caller keeps (`RenderPool`): the same bits as on rayon's global
//! pool for any pool size, every tile traced by one of the pool's own threads, and two
//! renders side by side on pools of their own.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // Tests may fail loudly.

mod common;

use common::film_bits;
use common::scenes::glass_and_matte_balls;

use glint_core::film::Tile;
use glint_core::render::{
    RenderError, RenderObserver, RenderPart, RenderPool, RenderSettings, TileOutcome, Unobserved, render,
};
use std::collections::HashSet;
use std::sync::Mutex;
use std::thread::ThreadId;

fn settings() -> RenderSettings {
    RenderSettings { width: 37, height: 29, samples_per_axis: 2, tile_size: 8, ..RenderSettings::default() }
}

/// Where each tile was finished: the thread, and what rayon says of the pool it is on.
#[derive(Default)]
struct Threads {
    seen: Mutex<Vec<(ThreadId, Option<usize>, usize)>>,
}

impl RenderObserver for Threads {
    fn tile_finished(&self, _finished: usize, _total: usize) {
        let here = (std::thread::current().id(), rayon::current_thread_index(), rayon::current_num_threads());
        self.seen.lock().unwrap().push(here);
    }
}

/// The ids of every thread of `pool`, each asked on its own thread.
fn pool_threads(pool: &RenderPool) -> HashSet<ThreadId> {
    pool.run(|| rayon::broadcast(|_| std::thread::current().id())).into_iter().collect()
}

/// Checks that every tile of a render on `pool` was finished on one of its threads.
fn assert_ran_on(pool: &RenderPool, threads: &Threads, tiles: usize) {
    let own = pool_threads(pool);
    assert_eq!(own.len(), pool.threads());
    let seen = threads.seen.lock().unwrap();
    assert_eq!(seen.len(), tiles, "every tile is reported once");
    for (id, index, count) in seen.iter() {
        assert!(own.contains(id), "a tile was traced off the pool, on {id:?}");
        assert!(index.is_some_and(|index| index < pool.threads()), "thread index {index:?}");
        assert_eq!(*count, pool.threads());
    }
}

#[test]
fn pools_of_one_and_three_threads_give_the_default_render_s_bits() {
    let scene = glass_and_matte_balls();
    let settings = settings();
    let default = render(&scene, &settings, &Unobserved).unwrap();
    let tiles = default.tile_outcomes.len();
    assert!(tiles > 3, "enough tiles to share out: {tiles}");
    for size in [1, 3] {
        let pool = RenderPool::new(size).unwrap();
        assert_eq!(pool.threads(), size);
        let threads = Threads::default();
        let output = pool.render(&scene, &settings, &threads).unwrap();
        assert!(film_bits(&output.film) == film_bits(&default.film), "a pool of {size} changed a pixel");
        assert_eq!(output.stats.threads, size);
        assert_eq!(output.stats.rays.camera, default.stats.rays.camera);
        assert_ran_on(&pool, &threads, tiles);
        // Settings naming the pool's own count run there too.
        let named = RenderSettings { threads: Some(size), ..settings.clone() };
        let threads = Threads::default();
        let output = pool.render(&scene, &named, &threads).unwrap();
        assert!(film_bits(&output.film) == film_bits(&default.film));
        assert_ran_on(&pool, &threads, tiles);
    }
}

#[test]
fn a_part_renders_on_the_pool_with_the_whole_render_s_bits() {
    let scene = glass_and_matte_balls();
    let settings = settings();
    let whole = render(&scene, &settings, &Unobserved).unwrap();
    let part = RenderPart { region: Tile { x0: 5, y0: 3, x1: 30, y1: 20 }, first_sample: 0, sample_count: 4 };
    let pool = RenderPool::new(3).unwrap();
    let threads = Threads::default();
    let output = pool.render_part(&scene, &settings, &part, &threads).unwrap();
    assert_eq!((output.film.width(), output.film.height()), (25, 17));
    for y in 3..20 {
        for x in 5..30 {
            let (got, wanted) = (output.film.pixel(x - 5, y - 3), whole.film.pixel(x, y));
            assert_eq!(got.to_array().map(f32::to_bits), wanted.to_array().map(f32::to_bits), "pixel ({x}, {y})");
        }
    }
    let rendered = output.tile_outcomes.iter().filter(|outcome| **outcome == TileOutcome::Rendered).count();
    assert!(rendered > 1 && rendered < output.tile_outcomes.len(), "the part is some of the tiles: {rendered}");
    assert_ran_on(&pool, &threads, rendered);
}

#[test]
fn two_renders_run_side_by_side_each_on_its_own_pool() {
    let scene = glass_and_matte_balls();
    let settings = settings();
    let default = render(&scene, &settings, &Unobserved).unwrap();
    let (one, three) = (RenderPool::new(1).unwrap(), RenderPool::new(3).unwrap());
    let (on_one, on_three) = (Threads::default(), Threads::default());
    let (first, second) = std::thread::scope(|scope| {
        let first = scope.spawn(|| one.render(&scene, &settings, &on_one).unwrap());
        let second = scope.spawn(|| three.render(&scene, &settings, &on_three).unwrap());
        (first.join().unwrap(), second.join().unwrap())
    });
    assert!(film_bits(&first.film) == film_bits(&default.film) && film_bits(&second.film) == film_bits(&default.film));
    let tiles = default.tile_outcomes.len();
    assert_ran_on(&one, &on_one, tiles);
    assert_ran_on(&three, &on_three, tiles);
    assert!(pool_threads(&one).is_disjoint(&pool_threads(&three)));
}

#[test]
fn settings_that_ask_for_another_count_or_an_empty_pool_are_refused() {
    let scene = glass_and_matte_balls();
    let pool = RenderPool::new(3).unwrap();
    let other = RenderSettings { threads: Some(2), ..settings() };
    let error = pool.render(&scene, &other, &Unobserved).unwrap_err();
    assert_eq!(
        error,
        RenderError::ThreadPool { threads: 2, reason: "the render pool given has 3 threads".to_string() }
    );
    assert_eq!(error.to_string(), "cannot start 2 render threads: the render pool given has 3 threads");
    assert!(matches!(RenderPool::new(0), Err(RenderError::ThreadPool { threads: 0, .. })));
}
