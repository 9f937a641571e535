#!/usr/bin/env python3
"""Checks that keep the layout honest (issue 29), run by CTest:

  layers ROOT LAYER...   every include in lib/ goes down the layer order (given lowest first, as
                         lib/CMakeLists.txt's SPARSEDG_LAYERS) or sideways within a layer, and
                         the files of lib/ include each other without a circle
  paths ROOT             every source or doc path named in a comment or a document exists
  tests ROOT             every lib source has its test file tests/<layer>/test_<name>.cpp, or a
                         line in tests/architecture/untested_sources.txt saying why not
  lengths ROOT           no source (C++ or Python, in lib/, app/, python/, tests/, scripts/) is
                         longer than 700 lines: one concept per file

Each prints what it found wrong, one line each, and exits 1 if anything was.
"""
import os
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)


def tracked_files(root):
    out = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True)
    if out.returncode == 0 and out.stdout.strip():
        return [line for line in out.stdout.splitlines() if os.path.exists(os.path.join(root, line))]
    found = []  # not a git checkout (a source tarball): walk it
    for base, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith(".") and not d.startswith("build") and d != "node_modules"]
        found += [os.path.relpath(os.path.join(base, f), root) for f in files]
    return found


def lib_files(files):
    """(path, layer, concept) of the core library's sources and public headers."""
    result = []
    for path in files:
        m = re.match(r"lib/(?:include/sparsedg|src)/([^/]+)/(.+)\.(h|cpp|inl)$", path)
        if m:
            # A private header <name>_impl (a class's state shared by its sources) is part of <name>.
            concept = re.sub(r"_impl$", "", m.group(2))
            result.append((path, m.group(1), m.group(1) + "/" + concept))
    return result


def check_layers(root, layers):
    files = tracked_files(root)
    problems = []
    rank = {layer: i for i, layer in enumerate(layers)}
    nodes = lib_files(files)
    concept_of = {path: concept for path, _, concept in nodes}
    graph = {concept: set() for _, _, concept in nodes}
    for path, layer, concept in nodes:
        if layer not in rank:
            problems.append(f"{path}: folder '{layer}' is not a layer of lib/CMakeLists.txt's SPARSEDG_LAYERS")
            continue
        text = open(os.path.join(root, path), encoding="utf-8").read()
        for included in INCLUDE.findall(text):
            target = None
            if included.startswith("sparsedg/"):
                parts = included.split("/")
                other = parts[1]
                if other not in rank:
                    problems.append(f"{path}: includes {included}, which is in no layer")
                    continue
                if rank[other] > rank[layer]:
                    problems.append(f"{path}: {layer} includes {included}, a layer above it "
                                    f"(order: {' < '.join(layers)})")
                target = "lib/include/" + included
            else:  # a private header beside the source
                local = os.path.normpath(os.path.join(os.path.dirname(path), included))
                if local in concept_of:
                    target = local
            if target in concept_of and concept_of[target] != concept:
                graph[concept].add(concept_of[target])
    problems += [f"include circle: {' -> '.join(c)} -> {c[0]}" for c in circles(graph)]
    return problems


def circles(graph):
    """The strongly connected components of more than one node (Tarjan), each as a path."""
    index, low, on_stack, stack, result = {}, {}, set(), [], []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                result.append(sorted(component))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return result


# A path-like token: a name with one of the project's source or document extensions.
PATH = re.compile(r"(?<![\w./<>*{$%-])((?:[\w.-]+/)*[\w-]+\.(?:h|cpp|inl|py|md|sh))(?![\w<>*{}/])")
SOURCE_EXT = (".h", ".cpp", ".inl", ".py", ".sh", ".cmake", ".txt")


def comment_text(path, text):
    """The comments of a source file (C++ // and /* */, # for Python, shell and CMake)."""
    if path.endswith((".h", ".cpp", ".inl")):
        parts = re.findall(r"//[^\n]*|/\*.*?\*/", text, re.S)
        return "\n".join(parts)
    return "\n".join(re.findall(r"#[^\n]*", text))


def system_header_names():
    names = set()
    for base, _, files in os.walk("/usr/include"):
        names.update(files)
    return names


def check_paths(root):
    files = tracked_files(root)
    tracked = set(files)
    basenames = {os.path.basename(f) for f in files}
    system = system_header_names()
    problems = []
    for path in files:
        name = os.path.basename(path)
        if path.endswith(".md"):
            # A data set's SOURCE.md names files of the repository it came from, not of ours.
            if path.startswith("tests/gltf/validator/") or (path.startswith("data/") and name == "SOURCE.md"):
                continue
            text = open(os.path.join(root, path), encoding="utf-8", errors="replace").read()
            text = re.sub(r"https?://\S+", "", text)
        elif path.endswith(SOURCE_EXT) or name == "CMakeLists.txt" or name in ("setup.sh", "run"):
            if path.startswith(("tests/fuzz/corpus/", "tests/gltf/validator/")):
                continue
            text = comment_text(path, open(os.path.join(root, path), encoding="utf-8", errors="replace").read())
        else:
            continue
        for line_no, line in enumerate(text.splitlines(), 1):
            for token in PATH.findall(line):
                if not exists(token, path, tracked, basenames, system):
                    problems.append(f"{path}: names {token}, which does not exist")
    return sorted(set(problems))


def exists(token, citing, tracked, basenames, system):
    token = token.lstrip("./") if token.startswith("./") else token
    if "/" not in token:
        return token in basenames or token in system
    if token.startswith(("build", "usr/", "tmp/")):
        return True
    here = os.path.dirname(citing)
    candidates = [token, os.path.normpath(os.path.join(here, token))]
    if any(c in tracked for c in candidates):
        return True
    # A path relative to one of the project's include roots or folders, or a suffix of one.
    return any(f.endswith("/" + token) for f in tracked)


def check_tests(root):
    files = tracked_files(root)
    tracked = set(files)
    exceptions_path = os.path.join(root, "tests/architecture/untested_sources.txt")
    exceptions = {}
    for line in open(exceptions_path, encoding="utf-8"):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        source, _, reason = line.partition(":")
        if not reason.strip():
            return [f"{exceptions_path}: '{source}' gives no reason"]
        exceptions[source.strip()] = reason.strip()
    problems = []
    for path in files:
        m = re.match(r"lib/(?:src/([^/]+)/(?:.+/)?|gltf/src/())([^/]+)\.cpp$", path)
        if not m:
            continue
        layer = m.group(1) if m.group(1) is not None else "gltf"
        expected = f"tests/{layer}/test_{m.group(3)}.cpp"
        if expected in tracked:
            if path in exceptions:
                problems.append(f"{path} has {expected}: remove it from untested_sources.txt")
        elif path not in exceptions:
            problems.append(f"{path}: no {expected} (write one, or say why in tests/architecture/untested_sources.txt)")
    for source in exceptions:
        if source not in tracked:
            problems.append(f"untested_sources.txt lists {source}, which does not exist")
    return problems


MAX_LINES = 700
SOURCE = re.compile(r"^(lib|app|python|tests|scripts)/.+\.(h|cpp|inl|py)$")


def check_lengths(root):
    problems = []
    for path in sorted(tracked_files(root)):
        if not SOURCE.match(path):
            continue
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            lines = sum(1 for _ in f)
        if lines > MAX_LINES:
            problems.append(f"{path}: {lines} lines, more than {MAX_LINES} (split it by concept)")
    return problems


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    command, root = argv[1], argv[2]
    if command == "layers":
        problems = check_layers(root, argv[3:])
    elif command == "paths":
        problems = check_paths(root)
    elif command == "tests":
        problems = check_tests(root)
    elif command == "lengths":
        problems = check_lengths(root)
    else:
        print(__doc__)
        return 2
    for p in problems:
        print(p)
    print(f"{command}: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
