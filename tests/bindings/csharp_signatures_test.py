#!/usr/bin/env python3
"""The C# P/Invoke declarations (bindings/csharp/ReactganRuntime.cs) match the C header
(bindings/c/reactgan_runtime.h): the same functions, each with the same return type and
parameters in the same order, marshalled as the C types need; the Status enum has the
header's values. A mismatch here is a crash in a Unity game, not a compile error.

    csharp_signatures_test.py REPOSITORY
"""
import re
import sys
from pathlib import Path

# What each C type must be on the C# side (return types and parameters).
RETURNS = {"const char*": "IntPtr", "int": "int", "float": "float", "void": "void",
           "reactgan_status": "Status"}
PARAMETERS = {
    "const char*": "[MarshalAs(UnmanagedType.LPUTF8Str)] string",
    "int": "int",
    "float": "float",
    "const float*": "float[]",
    "float*": "[Out] float[]",
    "int*": "out int",
    "reactgan_model*": "IntPtr",
    "const reactgan_model*": "IntPtr",
    "reactgan_reactor*": "IntPtr",
    "const reactgan_reactor*": "IntPtr",
    "reactgan_model**": "out IntPtr",
    "reactgan_reactor**": "out IntPtr",
}


def squash(text):
    return re.sub(r"\s+", " ", text).strip()


def c_type(declaration):
    """'const float* b_start' -> 'const float*'; 'void' -> None (no parameters)."""
    declaration = squash(declaration).replace(" *", "*")
    if declaration == "void":
        return None
    return re.sub(r"\s*\b\w+$", "", declaration)


def header_functions(header):
    text = re.sub(r"/\*.*?\*/", "", header.read_text(), flags=re.S)
    functions = {}
    for ret, name, params in re.findall(r"REACTGAN_API\s+([\w\s\*]+?)\s*\b(reactgan_\w+)\(([^)]*)\);",
                                        text):
        types = [c_type(p) for p in params.split(",")]
        functions[name] = (squash(ret).replace(" *", "*"), [t for t in types if t])
    return functions


def csharp_functions(source):
    text = source.read_text()
    functions = {}
    pattern = r"public static extern\s+(\w+)\s+(reactgan_\w+)\((.*?)\);"
    for ret, name, params in re.findall(pattern, text, re.S):
        declared = [squash(re.sub(r"\s*\b\w+$", "", p)) for p in params.split(",") if p.strip()]
        functions[name] = (ret, declared)
    return functions


def enum_values(header, source):
    c_values = dict((n, int(v)) for n, v in re.findall(r"REACTGAN_(\w+) = (\d+)", header.read_text()))
    cs_block = re.search(r"public enum Status\s*\{(.*?)\}", source.read_text(), re.S).group(1)
    cs_values = dict((n, int(v)) for n, v in re.findall(r"(\w+) = (\d+)", cs_block))
    camel = {"".join(w.capitalize() for w in n.split("_")): v for n, v in c_values.items()}
    return camel, cs_values


def main():
    root = Path(sys.argv[1])
    header = root / "bindings/c/reactgan_runtime.h"
    source = root / "bindings/csharp/ReactganRuntime.cs"
    c_functions, cs_functions = header_functions(header), csharp_functions(source)
    problems = []
    if len(c_functions) < 15:
        problems.append(f"read only {len(c_functions)} functions from {header}")
    for name in sorted(set(c_functions) | set(cs_functions)):
        if name not in cs_functions:
            problems.append(f"{name}: in the header, not declared in C#")
            continue
        if name not in c_functions:
            problems.append(f"{name}: declared in C#, not in the header")
            continue
        (c_ret, c_params), (cs_ret, cs_params) = c_functions[name], cs_functions[name]
        if RETURNS.get(c_ret) != cs_ret:
            problems.append(f"{name}: returns {c_ret} in C, {cs_ret} in C# (expected {RETURNS.get(c_ret)})")
        if len(c_params) != len(cs_params):
            problems.append(f"{name}: {len(c_params)} parameters in C, {len(cs_params)} in C#")
            continue
        for i, (c, cs) in enumerate(zip(c_params, cs_params)):
            if PARAMETERS.get(c) != cs:
                problems.append(f"{name}: parameter {i + 1} is {c} in C, '{cs}' in C# "
                                f"(expected '{PARAMETERS.get(c)}')")
    c_enum, cs_enum = enum_values(header, source)
    if c_enum != cs_enum:
        problems.append(f"Status: C has {c_enum}, C# {cs_enum}")
    for problem in problems:
        print(problem)
    print(f"{len(c_functions)} functions compared, {len(problems)} mismatches")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
