#!/usr/bin/env python3
"""Write random64-20.map and random64-20.map.scen, a MovingAI-format random grid.

Usage: python3 derive_random_grid.py OUTPUT_DIR

A 64 x 64 grid in the format of the MovingAI pathfinding benchmarks (Sturtevant 2012,
"Benchmarks for Grid-Based Pathfinding"), built like their "random" maps: each cell is
blocked with probability 0.2, from Python's Mersenne Twister seeded with 2009, so the
output is the same on every machine. The scenario file lists start-goal pairs of free
cells joined through free cells sharing edges (the only way through for a point robot,
since replan's obstacles are closed and cells touching at a corner close the gap), each
with its optimal octile length (diagonal moves only between two free cardinal
neighbours, as in MovingAI's scenarios), longest last.
"""

import heapq
import math
import os
import random
import sys

SIZE, BLOCKED_FRACTION, SEED = 64, 0.2, 2009
NAME = "random64-20.map"


def make_grid(rng):
    return [["@" if rng.random() < BLOCKED_FRACTION else "." for _ in range(SIZE)] for _ in range(SIZE)]


def edge_component(grid, start):
    """The free cells reachable from start through shared edges."""
    seen, stack = {start}, [start]
    while stack:
        x, y = stack.pop()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < SIZE and 0 <= ny < SIZE and grid[ny][nx] == "." and (nx, ny) not in seen:
                seen.add((nx, ny))
                stack.append((nx, ny))
    return seen


def octile_lengths(grid, start):
    """Dijkstra over 8 neighbours, diagonals only past two free cardinal cells."""
    lengths, queue = {start: 0.0}, [(0.0, start)]
    while queue:
        length, (x, y) = heapq.heappop(queue)
        if length > lengths[(x, y)]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                nx, ny = x + dx, y + dy
                if (dx, dy) == (0, 0) or not (0 <= nx < SIZE and 0 <= ny < SIZE) or grid[ny][nx] != ".":
                    continue
                if dx and dy and (grid[y][nx] != "." or grid[ny][x] != "."):
                    continue
                step = math.sqrt(2) if dx and dy else 1.0
                if length + step < lengths.get((nx, ny), math.inf):
                    lengths[(nx, ny)] = length + step
                    heapq.heappush(queue, (length + step, (nx, ny)))
    return lengths


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    rng = random.Random(SEED)
    grid = make_grid(rng)
    # Corners kept free so the longest scenario runs corner to corner.
    start, goal = (1, 1), (SIZE - 2, SIZE - 2)
    grid[start[1]][start[0]] = grid[goal[1]][goal[0]] = "."
    component = edge_component(grid, start)
    if goal not in component:
        sys.exit("the corners are not joined; choose another seed")
    with open(os.path.join(out, NAME), "w") as f:
        f.write(f"type octile\nheight {SIZE}\nwidth {SIZE}\nmap\n")
        for row in grid:
            f.write("".join(row) + "\n")
    cells = sorted(component)
    pairs = [(cells[rng.randrange(len(cells))], cells[rng.randrange(len(cells))]) for _ in range(4)]
    pairs.append((start, goal))
    lines = []
    for a, b in pairs:
        length = octile_lengths(grid, a).get(b)
        if length is None:
            continue
        lines.append((length, a, b))
    lines.sort()
    with open(os.path.join(out, NAME + ".scen"), "w") as f:
        f.write("version 1\n")
        for length, a, b in lines:
            f.write(f"{int(length // 4)}\t{NAME}\t{SIZE}\t{SIZE}\t{a[0]}\t{a[1]}\t{b[0]}\t{b[1]}\t{length:.8f}\n")
    blocked = sum(row.count("@") for row in grid)
    print(f"{NAME}: {blocked} of {SIZE * SIZE} cells blocked; corner pair length {lines[-1][0]:.8f}")


if __name__ == "__main__":
    main()
