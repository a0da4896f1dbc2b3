# Copyright 2026 rescue_sim developers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.


"""
The packages' XML as ament_xmllint checks it: well formed, and package.xml valid format 3.

ament_xmllint validates against the schema its xml-model line names, which it fetches from
download.ros.org; with no network here the format-3 rules are checked by catkin_pkg's parser
(the one colcon's ROS extension reads package.xml with), which refuses what the schema
refuses that colcon would read (a missing name, version or licence, a bad version string).
"""
from pathlib import Path
import xml.etree.ElementTree as ET

from catkin_pkg.package import InvalidPackage, parse_package
import pytest

SRC = Path(__file__).resolve().parents[2]
XML = sorted(p for p in SRC.rglob('*.xml')) + sorted(SRC.rglob('*.launch.xml'))


@pytest.mark.linter
@pytest.mark.parametrize('path', XML, ids=lambda p: str(p.relative_to(SRC)))
def test_xml_is_well_formed(path):
    ET.parse(path)


@pytest.mark.linter
@pytest.mark.parametrize('path', sorted(SRC.rglob('package.xml')),
                         ids=lambda p: str(p.relative_to(SRC)))
def test_package_xml_is_format_3(path):
    pkg = parse_package(path)
    assert pkg.package_format == 3
    assert pkg.name == path.parent.name and pkg.licenses and pkg.maintainers


def test_a_bad_package_xml_is_refused(tmp_path):
    (tmp_path / 'package.xml').write_text(
        '<?xml version="1.0"?>\n<package format="3"><name>x</name><version>one</version>'
        '<description>d</description><maintainer email="a@b.c">m</maintainer></package>\n')
    with pytest.raises(InvalidPackage):
        parse_package(tmp_path / 'package.xml')
