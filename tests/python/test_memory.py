"""A thousand figures drawn in one process do not grow it: the GL stack is made once and each
Scene's memory goes with it."""

import gc

import rotviz


def resident_kib():
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError("no VmRSS in /proc/self/status")


def test_a_thousand_renders_do_not_grow_the_process():
    def draw(count):
        for k in range(count):
            scene = rotviz.Scene(size=(64, 48), axis=(0, 0, 1), angle=k % 180 + 1)
            assert scene.png()
            assert scene.image().shape == (48, 64, 4)

    draw(100)  # the GL stack, the shader cache, the allocator's pools: made by now
    gc.collect()
    before = resident_kib()
    draw(1000)
    gc.collect()
    grown = resident_kib() - before
    assert grown < 8 * 1024, f"the process grew by {grown} KiB over 1000 renders"
