//! Work spread over the machine's cores.

/// Map `f` over `items` on one thread per core, keeping the order of the items. The threads
/// take the next item as they finish one (jobs differ in size by an order of magnitude: a
/// static split left one thread idle); each result goes to its item's slot, so the output does
/// not depend on which thread ran what. Threads run at this one level: `f` starts none.
pub fn parallel_map<T: Send, U: Send>(items: Vec<T>, f: impl Fn(T) -> U + Sync) -> Vec<U> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(items.len());
    if threads < 2 {
        return items.into_iter().map(f).collect();
    }
    let n = items.len();
    let queue = std::sync::Mutex::new(items.into_iter().enumerate());
    let work = || {
        let mut done: Vec<(usize, U)> = Vec::new();
        loop {
            let next = queue.lock().expect("work queue").next();
            match next {
                Some((k, item)) => done.push((k, f(item))),
                None => return done,
            }
        }
    };
    let results: Vec<Vec<(usize, U)>> = std::thread::scope(|scope| {
        let helpers: Vec<_> = (1..threads).map(|_| scope.spawn(work)).collect();
        let mut all = vec![work()];
        all.extend(
            helpers
                .into_iter()
                .map(|h| h.join().expect("worker thread")),
        );
        all
    });
    let mut slots: Vec<Option<U>> = (0..n).map(|_| None).collect();
    for (k, u) in results.into_iter().flatten() {
        slots[k] = Some(u);
    }
    slots
        .into_iter()
        .map(|u| u.expect("every item mapped"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_item_once_in_its_place() {
        let items: Vec<u64> = (0..1000).collect();
        let squares = parallel_map(items, |k| {
            // Uneven work, so the threads finish out of order.
            (0..(k % 7) * 1000).fold(k * k, |a, _| std::hint::black_box(a))
        });
        assert_eq!(squares, (0..1000u64).map(|k| k * k).collect::<Vec<_>>());
        assert!(parallel_map(Vec::<u8>::new(), |x| x).is_empty());
    }
}
