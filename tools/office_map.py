"""An office-like occupancy map in the ROS map_server format for the map example
(crates/safe-mra/scenarios/sensors/office.{pgm,yaml}): 20 m x 12 m at 5 cm, outer walls,
a corridor, four rooms with doors, furniture, and unknown space outside the building.
    python3 tools/office_map.py crates/safe-mra/scenarios/sensors
"""
import os
import sys

RES = 0.05
W, H = 20.0, 12.0
FREE, WALL, UNKNOWN = 254, 0, 205


def main(out):
    nx, ny = int(round((W + 2) / RES)), int(round((H + 2) / RES))  # 1 m of margin each side
    img = [[UNKNOWN] * nx for _ in range(ny)]

    def fill(x0, y0, x1, y1, v):
        """World rectangle [x0, x1] x [y0, y1] (m, building frame) -> value v."""
        for j in range(ny):
            y = (ny - 1 - j + 0.5) * RES - 1.0  # row 0 is the top
            if y0 <= y <= y1:
                row = img[j]
                for i in range(nx):
                    x = (i + 0.5) * RES - 1.0
                    if x0 <= x <= x1:
                        row[i] = v

    t = 0.15
    fill(0, 0, W, H, FREE)
    # outer walls
    fill(0, 0, W, t, WALL)
    fill(0, H - t, W, H, WALL)
    fill(0, 0, t, H, WALL)
    fill(W - t, 0, W, H, WALL)
    # the corridor y in [5, 7]: walls on both sides with doors
    fill(0, 5 - t, W, 5, WALL)
    fill(0, 7, W, 7 + t, WALL)
    for x in (2.5, 12.0):  # doors south
        fill(x, 5 - t, x + 1.2, 5, FREE)
    for x in (6.0, 16.0):  # doors north
        fill(x, 7, x + 1.2, 7 + t, FREE)
    # rooms: walls between them
    fill(9.0, 0, 9.0 + t, 5, WALL)
    fill(10.5, 7, 10.5 + t, H, WALL)
    # furniture
    fill(1.0, 1.0, 3.0, 2.0, WALL)  # desk
    fill(5.0, 2.5, 6.5, 4.0, WALL)  # table
    fill(13.5, 1.0, 15.0, 3.5, WALL)  # cabinet
    fill(2.0, 9.0, 4.0, 10.5, WALL)  # sofa
    fill(13.0, 9.5, 14.0, 10.5, WALL)  # printer
    fill(17.5, 8.5, 19.5, 9.5, WALL)  # shelf
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "office.pgm"), "wb") as f:
        f.write(f"P5\n# office-like map, tools/office_map.py\n{nx} {ny}\n255\n".encode())
        for row in img:
            f.write(bytes(row))
    with open(os.path.join(out, "office.yaml"), "w") as f:
        f.write("image: office.pgm\nresolution: 0.05\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
