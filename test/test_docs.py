"""The documentation stays true: the generated parameter page, the README's size, and no
commit hashes in the pages (a figure names the command that made it, not a commit)."""
import pathlib
import re

from spsoipf_ros.tools.parameter_reference import main, reference

ROOT = pathlib.Path(__file__).resolve().parents[1]
HASH = re.compile(r'\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}\b')


def test_parameter_reference_page_is_current():
    assert (ROOT / 'docs' / 'parameters.md').read_text() == reference()
    assert main(['--check', str(ROOT / 'docs' / 'parameters.md')]) == 0


def test_parameter_reference_names_every_parameter_with_its_range():
    page = reference()
    for name in ('max_linear_velocity', 'braking_check', 'guidance_in_background',
                 'scan_preset', 'lockstep'):
        assert f'| `{name}` |' in page
    assert '| `max_linear_velocity` | `0.8` | [0.01, 5] |' in page


def test_readme_is_a_short_manual_and_no_page_names_a_commit():
    readme = (ROOT / 'README.md').read_text()
    assert len(readme.splitlines()) < 150
    for page in ('benchmark.md', 'perception.md'):              # current tables, not history
        assert len((ROOT / 'docs' / page).read_text().splitlines()) < 400, page
    for page in [ROOT / 'README.md', ROOT / 'CHANGELOG.rst', *(ROOT / 'docs').glob('*.md')]:
        found = HASH.findall(page.read_text())
        assert not found, (page.name, found)


LINK = re.compile(r'\]\(([^)\s]+)\)')


def slug(heading):
    """A heading's anchor as GitHub makes it: lower case, punctuation dropped, spaces to -."""
    text = re.sub(r'[^\w\- ]', '', heading.strip().lower())
    return text.replace(' ', '-')


def anchors(page):
    return {slug(line.lstrip('#')) for line in page.read_text().splitlines()
            if line.startswith('#')}


def test_every_link_in_the_manual_leads_to_a_page_and_heading_of_this_repository():
    pages = [ROOT / 'README.md', *(ROOT / 'docs').glob('*.md')]
    broken = []
    for page in pages:
        for target in LINK.findall(page.read_text()):
            if target.startswith(('http://', 'https://', 'mailto:')):
                continue
            path, _, anchor = target.partition('#')
            dest = (page.parent / path).resolve() if path else page
            if ROOT not in dest.parents and dest != ROOT or not dest.exists() \
                    or (anchor and dest.suffix == '.md' and anchor not in anchors(dest)):
                broken.append((page.name, target))
    assert not broken, broken
    text = ' '.join(p.read_text() for p in pages)
    assert '../shared' not in text                  # nothing a user reads points outside
