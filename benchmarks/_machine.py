"""The machine a benchmark ran on, printed with every run: figures differ between machines.

``cpu_model()`` gives the processor's name and, on Linux, its family and model, the AMD or
Intel microarchitecture they stand for where known, and the vector features the compiled loops
use. "AMD EPYC" alone names Zen 1 (128-bit floating-point units: a 256-bit AVX2 instruction
runs as two halves) and Zen 3 (256-bit units) alike, and the batched RK4 loop's gain per core
differs between them by about 1.7x.
"""

from __future__ import annotations

import platform

#: AMD families and models (inclusive ranges) by microarchitecture (AMD's processor guides).
_AMD = {
    23: ((0x00, 0x2F, "Zen / Zen+"), (0x30, 0xFF, "Zen 2")),
    25: (
        (0x00, 0x0F, "Zen 3"),
        (0x10, 0x1F, "Zen 4"),
        (0x20, 0x5F, "Zen 3"),
        (0x60, 0xAF, "Zen 4"),
    ),
    26: ((0x00, 0xFF, "Zen 5"),),
}
#: The instruction-set features that decide the compiled loops' vector width.
_FEATURES = ("avx2", "fma", "avx512f")


def _cpuinfo() -> dict[str, str]:
    """The first processor's entries of /proc/cpuinfo (empty where there is none)."""
    entries: dict[str, str] = {}
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if not line.strip():
                    break
                key, _, value = line.partition(":")
                entries[key.strip()] = value.strip()
    except OSError:
        pass
    return entries


def cpu_model() -> str:
    """``"AMD EPYC (family 25 model 1: Zen 3; avx2 fma)"``, or the platform's processor."""
    info = _cpuinfo()
    name = info.get("model name") or platform.processor() or platform.machine()
    try:
        family, model = int(info["cpu family"]), int(info["model"])
    except (KeyError, ValueError):
        return name
    known = ""
    if info.get("vendor_id") == "AuthenticAMD":
        known = next((f": {arch}" for low, high, arch in _AMD.get(family, ())
                      if low <= model <= high), "")  # fmt: skip
    flags = set(info.get("flags", "").split())
    features = " ".join(f for f in _FEATURES if f in flags) or "no avx2"
    return f"{name} (family {family} model {model}{known}; {features})"
