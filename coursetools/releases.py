"""Where a release notebook comes from: the digest of its lecture, recorded and compared.

``course.py assignments`` writes each ``release/NN_name.ipynb`` with the digest of the
lecture notebook it was built from and of the chapter's table in ``answers.toml`` (its
answers, units and tolerances) (``stamp``, in the release's metadata under
``sdofkit-course``). ``course.py student-repo DEST --assignments ASG`` publishes those
releases (self-checks, no solutions) as the student's lecture notebooks, and only when each
was built from the very notebook and answer spec of the commit it publishes
(``release_notebooks``): a release built before a lecture changed would check a student's
answers against the old lecture's values, and one built before a tolerance changed with the
old tolerance, so it is refused with a message to rebuild the assignments.

Nothing here imports otter or runs a notebook: publishing stays as fast as without releases.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

KEY = "sdofkit-course"  # the release's metadata that says where it comes from
REBUILD = ("rebuild the assignments from the notebooks of the commit published: python3 "
           "course.py assignments ASG")


def source_digest(nb: dict) -> str:
    """The SHA-256 of a notebook's (or an answers.toml table's) content, whatever its JSON
    layout.

    Parameters
    ----------
    nb : dict
        The notebook as JSON (``json.loads`` of the file, or an nbformat node).

    Returns
    -------
    str
        The hexadecimal digest of its canonical JSON (sorted keys, no spaces), so that a
        notebook re-saved with another indentation keeps its digest.
    """
    text = json.dumps(nb, sort_keys=True, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def stamp(release: dict, source: dict, name: str, answers: dict) -> dict:
    """Record in ``release``'s metadata the lecture and the answer spec it was built from
    (changed in place).

    Parameters
    ----------
    release : dict
        The release notebook otter wrote.
    source : dict
        The lecture notebook it was built from, as JSON.
    name : str
        The lecture's file name, e.g. ``04_free_vibration.ipynb``.
    answers : dict
        The lecture's table of ``answers.toml`` (``tomllib``'s, as read).

    Returns
    -------
    dict
        ``release``, with ``metadata["sdofkit-course"] = {"source": "notebooks/<name>",
        "source-sha256": <digest>, "answers-sha256": <digest of the table>}``.
    """
    release["metadata"][KEY] = {"source": f"notebooks/{name}",
                                "source-sha256": source_digest(source),
                                "answers-sha256": source_digest(answers)}
    return release


def release_notebooks(assignments: Path, lectures: dict[str, dict],
                      spec: dict[str, dict]) -> dict[str, dict]:
    """The releases of ``assignments`` for the student's repository, checked against the
    lectures they replace.

    Parameters
    ----------
    assignments : Path
        The DEST of ``course.py assignments`` (its ``release/`` is read).
    lectures : dict
        File name -> the lecture notebook as JSON, at the commit being published.
    spec : dict
        ``answers.toml`` at the commit being published (``tomllib``'s), whose chapters
        (``04_free_vibration``, ...) must each have a release built from that table.

    Returns
    -------
    dict
        File name -> release notebook (JSON), for every chapter of ``spec``.

    Raises
    ------
    ValueError
        If ``assignments/release`` is missing, lacks a chapter's release, or holds one that
        was built from another version of its lecture or of its table in ``answers.toml``
        (or without a recorded digest).
    """
    folder, chapters = Path(assignments) / "release", set(spec)
    if not folder.is_dir():
        raise ValueError(f"--assignments must be the DEST of course.py assignments: "
                         f"{folder} is not a folder")
    missing = sorted(c for c in chapters if not (folder / f"{c}.ipynb").is_file())
    if missing:
        raise ValueError(f"{folder} has no release of {', '.join(missing)}: {REBUILD}")
    releases, stale = {}, []
    for chapter in sorted(chapters):
        name = f"{chapter}.ipynb"
        if name not in lectures:
            raise ValueError(f"answers.toml names {chapter}, which the commit has no "
                             f"notebooks/{name} for")
        release = json.loads((folder / name).read_text(encoding="utf-8"))
        recorded = release.get("metadata", {}).get(KEY, {})
        if (recorded.get("source-sha256") != source_digest(lectures[name])
                or recorded.get("answers-sha256") != source_digest(spec[chapter])):
            stale.append(chapter)
        releases[name] = release
    if stale:
        raise ValueError(f"the releases of {', '.join(stale)} in {folder} were not built "
                         "from the lecture notebooks and answers.toml of the commit "
                         f"published (stale): {REBUILD}")
    return releases
