"""ament_pep257 (the ament docstring conventions) over the package and its tests."""
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1]


@pytest.mark.linter
def test_pep257():
    main = pytest.importorskip('ament_pep257.main').main
    rc = main(argv=[str(PKG / 'rescue_sim'), str(PKG / 'test')])
    assert rc == 0, 'docstring style errors (see the output above)'
