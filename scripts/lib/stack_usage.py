#!/usr/bin/env python3
"""Static stack usage of the ECU images, from GCC's -fstack-usage and
-fcallgraph-info=su (the .ci files beside each object of a cross build).

For each image: the largest single frame, and the deepest call chain from the
reset handler (and from the model step where it is a function of its own),
summing the frames GCC reports. Functions GCC did not compile here (newlib's
sinf and cosf, libgcc's soft-float helpers, memset) have no frame in the graph:
they are named, not counted, so the chain is a lower bound on what it calls.
Indirect calls do not appear in the graph either. The painted measurement of
the self-test and the benchmark is the figure to trust; this is its cross-check.

usage: stack_usage.py BUILD_DIR [IMAGE ...]
"""
import re
import sys
from pathlib import Path

NODE = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)$')
# A link-time-optimised image's graph comes from its link (-dumpdir IMAGE.dir/lto/): a
# function local to a partition is titled with the partition's temporary object
# ("/tmp/ccX.ltrans0.o:systick_handler"), named apart by GCC where two clash (.lto_priv.N).
LTRANS = re.compile(r'^[^"]*\.ltrans\d+\.o:')
STEP = re.compile(r'model_step\(\)|RideSimulation<T>::step\(\)|::step\(\)')


def read_graph(image_dir):
    """The call graph of the .ci files under image_dir; of its lto/ folder alone where the image
    was linked with LTO (the objects' own .ci files there are older builds')."""
    frames, names, qualifiers, edges = {}, {}, {}, {}
    lto = image_dir / "lto"
    for ci in sorted((lto if lto.is_dir() else image_dir).rglob("*.ci")):
        text = ci.read_text()
        for title, label in NODE.findall(text):
            title = LTRANS.sub("", title)
            names.setdefault(title, label.split("\\n")[0])
            m = FRAME.search(label)
            if m:
                frames[title] = int(m.group(1))
                qualifiers[title] = m.group(2)
                names[title] = label.split("\\n")[0]
        for source, target in EDGE.findall(text):
            edges.setdefault(LTRANS.sub("", source), set()).add(LTRANS.sub("", target))
    return frames, names, qualifiers, edges


def deepest(root, frames, edges):
    """(bytes, chain, unknown callees on it, recursive) of the deepest chain from root."""
    memo, on_path = {}, set()
    recursive = [False]

    def walk(node):
        if node in memo:
            return memo[node]
        if node in on_path:
            recursive[0] = True
            return (0, [], set())
        on_path.add(node)
        best = (0, [], set())
        unknown = set()
        for callee in edges.get(node, ()):
            if callee not in frames:
                unknown.add(callee)
                continue
            sub = walk(callee)
            if sub[0] > best[0]:
                best = sub
        on_path.discard(node)
        result = (frames.get(node, 0) + best[0], [node] + best[1], unknown | best[2])
        memo[node] = result
        return result

    total, chain, unknown = walk(root)
    return total, chain, unknown, recursive[0]


def short(name):
    name = re.sub(r"\(.*", "", name)  # drop the parameter list
    name = re.sub(r"^.* ", "", name)  # and the return type
    return name.replace("halftruck::", "").replace("{anonymous}::", "")


def uncounted(titles, names):
    plain = sorted({short(names.get(t, t)).replace("__builtin_", "") for t in titles if t != "__indirect_call"})
    helpers = [n for n in plain if n.startswith("__aeabi_")]
    others = [n for n in plain if not n.startswith("__aeabi_")]
    parts = others + ([f"{len(helpers)} libgcc __aeabi_* helpers"] if helpers else [])
    if "__indirect_call" in titles:
        parts.append("indirect calls")
    return ", ".join(parts)


def report(build_dir, image):
    image_dir = build_dir / "tests" / "target" / "CMakeFiles" / f"{image}.dir"
    frames, names, qualifiers, edges = read_graph(image_dir)
    if not frames:
        print(f"{image}: no .ci files in {image_dir} (built without -fcallgraph-info?)")
        return
    largest = max(frames, key=frames.get)
    dynamic = [t for t, q in qualifiers.items() if q != "static"]
    print(f"{image}: largest frame {frames[largest]} B, {short(names[largest])}")
    roots = [("reset", "reset_handler")]
    roots += [("step", t) for t in frames if STEP.search(names[t]) and t != "reset_handler"]
    for what, root in roots:
        if root not in frames:
            continue
        total, chain, unknown, recursive = deepest(root, frames, edges)
        print(f"  deepest chain from {short(names[root])}: {total} B" + (" (RECURSION: unbounded)" if recursive else ""))
        print("    " + " > ".join(f"{short(names[t])} {frames[t]}" for t in chain))
        if unknown:
            print("    not counted (no frame known): " + uncounted(unknown, names))
    if "systick_handler" in frames:
        print(f"  plus an interrupt at any depth: systick_handler {frames['systick_handler']} B"
              " and the exception frame the core pushes (32 B, 104 B with the FPU's registers)")
    if dynamic:
        print("  dynamic frames: " + ", ".join(short(names[t]) for t in dynamic))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    build_dir = Path(sys.argv[1])
    images = sys.argv[2:] or sorted(p.name[:-4] for p in (build_dir / "tests/target/CMakeFiles").glob("*.dir"))
    for image in images:
        report(build_dir, image)


if __name__ == "__main__":
    main()
