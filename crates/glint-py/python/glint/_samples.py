"""Runs of a pixel's samples rendered apart, and put back together bit for bit.

glint averages a pixel's samples by halves: the mean of a run of samples is the two halves'
means weighted by their counts (the first half the smaller when the count is odd), down to
single samples (glint-core's render/sample_tree.rs). A run that is a node of that tree is
therefore a piece of the pixel's own arithmetic: rendered on its own
(``Scene.render(sample_range=...)``) and combined here with the same float32 operations, the
runs give the pixel bit for bit.
"""

import numpy as np


def _halves(first, count):
    """The two halves of a run, as (first, count) pairs; None for a single sample."""
    if count <= 1:
        return None
    left = count // 2
    return (first, left), (first + left, count - left)


def sample_runs(samples, parts):
    """``parts`` runs of ``samples`` samples that ``assemble_samples`` can combine: the run
    of all samples halved, largest run first, until there are ``parts`` (or every run is a
    single sample). In sample order."""
    if samples < 1 or parts < 1:
        raise ValueError("a pixel has at least one sample, and a split at least one part")
    runs = [(0, samples)]
    while len(runs) < parts:
        largest = max(runs, key=lambda run: run[1])
        halves = _halves(*largest)
        if halves is None:
            break
        index = runs.index(largest)
        runs[index : index + 1] = list(halves)
    return runs


def _combine(left, left_count, right, right_count):
    """glint-core's combine_means in float32: (l * nl + r * nr) / (nl + nr)."""
    weighted = left * np.float32(left_count) + right * np.float32(right_count)
    return weighted / np.float32(left_count + right_count)


def assemble_samples(parts, samples):
    """The image of all ``samples`` samples per pixel from images of runs of them: ``parts``
    maps each run ``(first, count)`` to its image (what ``Scene.render(sample_range=(first,
    count))`` returned). The runs must be nodes of the halving tree, as ``sample_runs``
    makes them, and cover every sample."""
    runs = {(int(first), int(count)): np.asarray(image, dtype=np.float32) for (first, count), image in parts.items()}
    covered = [0] * samples
    for first, count in runs:
        for index in range(first, first + count):
            if not 0 <= index < samples:
                raise ValueError(f"the run {(first, count)} is not within the {samples} samples")
            covered[index] += 1
    for index, times in enumerate(covered):
        if times != 1:
            raise ValueError(f"sample {index} is in {'none' if times == 0 else times} of the runs")
    misfit = ValueError(
        f"the runs {sorted(runs)} do not fall on the halving of {samples} samples; "
        "split with glint.sample_runs(samples, parts)"
    )

    def mean(first, count):
        if (first, count) in runs:
            return runs[(first, count)]
        halves = _halves(first, count)
        if halves is None:
            raise misfit
        (first_left, left), (first_right, right) = halves
        return _combine(mean(first_left, left), left, mean(first_right, right), right)

    return mean(0, samples)
