"""ament_flake8 (max line length 99, google import order) over the package and its tests."""
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1]


@pytest.mark.linter
def test_flake8():
    main = pytest.importorskip('ament_flake8.main').main_with_errors
    rc, errors = main(argv=[str(PKG / 'rescue_sim'), str(PKG / 'test'), '--linelength', '99'])
    assert rc == 0, f'{len(errors)} code style errors:\n' + '\n'.join(errors)
