"""The installed package: imported from SITE (argv[1]) alone, it morphs E
into F with E as frame 0. Run by CTest as python.installed after the package
tests install into their scratch prefix."""

import pathlib
import sys

site, data = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
sys.path.insert(0, str(site))

import fuzzymorph  # noqa: E402

where = pathlib.Path(fuzzymorph.__file__).resolve()
if not where.is_relative_to(site.resolve()):
    sys.exit(f"fuzzymorph imported from {where}, not from {site}")
m = fuzzymorph.morph((data / "glyph_sans_E.wkt").read_text(), (data / "glyph_sans_F.wkt").read_text())
first = m(0)["coordinates"][0]
if len(first) != 13 or len(m.frames(5)) != 5:
    sys.exit(f"unexpected frames: {first}")
print(f"fuzzymorph {fuzzymorph.__version__} from {where.parent}")
