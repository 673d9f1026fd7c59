#!/usr/bin/env python3
"""A blind panel's verdicts against its key (docs/drawing.md, "The blind panels").

    bench/panel_tally.py KEY VERDICTS

KEY is the file bench/panel_sheets.py wrote: one shuffle for every judge, or one per judge (--judges).
VERDICTS has one line per judge and sheet, as each judge's reply gave it:

    JUDGE SHEET A=6 B=5.5 ... | RANKING

JUDGE a name (with a per-judge key, the key's judge: 3 or judge_3), SHEET the sheet's number, then the
scores by letter (a letter the judge did not score is left out) and after the bar the letters best first,
e.g. "t1 2 A=5 B=6 C=2 D=5.5 E=5 F=1 | BDAECF". Lines starting with # are comments.

Prints, for each method, best first: its mean score, its mean rank, how many rankings put it first, and
its scores scene by scene in the judges' order; then how many rankings put each letter first, the check on
the sheets' positions (with one shuffle for all judges, a letter the near-identical candidates share a
bias for tells on whatever it labels).
"""
import collections
import json
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        key = json.load(f)
    per_judge = all(name.startswith("judge_") for name in key)
    scores = collections.defaultdict(list)
    ranks = collections.defaultdict(list)
    firsts = collections.Counter()
    letter_firsts = collections.Counter()
    by_scene = collections.defaultdict(lambda: collections.defaultdict(dict))
    judges, scenes = [], []
    with open(sys.argv[2]) as f:
        for number, line in enumerate(f, start=1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            try:
                left, ranking = line.split("|")
                judge, sheet, *marks = left.split()
                sheets = key[judge if judge.startswith("judge_") else f"judge_{judge}"] if per_judge else key
                entry = sheets[f"sheet_{sheet}"]
            except (ValueError, KeyError) as e:
                sys.exit(f"panel_tally.py: {sys.argv[2]}:{number}: {line!r}: {e!r} (see --help)")
            labels, scene = entry["labels"], entry["scene"]
            if judge not in judges:
                judges.append(judge)
            if scene not in scenes:
                scenes.append(scene)
            for mark in marks:
                letter, _, value = mark.partition("=")
                scores[labels[letter]].append(float(value))
                by_scene[labels[letter]][scene][judge] = value
            order = [letter for letter in ranking.strip() if letter in labels]
            if sorted(order) != sorted(labels):
                sys.exit(f"panel_tally.py: {sys.argv[2]}:{number}: the ranking {ranking.strip()!r} is not "
                         f"each of {''.join(sorted(labels))} once")
            for place, letter in enumerate(order, start=1):
                ranks[labels[letter]].append(place)
            firsts[labels[order[0]]] += 1
            letter_firsts[order[0]] += 1
    rankings = sum(letter_firsts.values())
    print(f"{len(judges)} judges, {rankings} rankings; scores by scene in the order {', '.join(judges)}")
    print("| method | " + " | ".join(scene.replace("_", " ") for scene in scenes) + " | mean | mean rank | first |")
    print("|---|" + "---|" * (len(scenes) + 3))
    for method in sorted(scores, key=lambda m: -sum(scores[m]) / len(scores[m])):
        cells = [", ".join(by_scene[method][scene].get(j, "—") for j in judges) for scene in scenes]
        mean = sum(scores[method]) / len(scores[method])
        rank = sum(ranks[method]) / len(ranks[method])
        print(f"| {method} | " + " | ".join(cells) + f" | {mean:.2f} | {rank:.2f} | {firsts[method]} of {rankings} |")
    print("first by letter: " + ", ".join(f"{letter} {letter_firsts[letter]}" for letter in sorted(letter_firsts)))


if __name__ == "__main__":
    main()
