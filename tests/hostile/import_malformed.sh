#!/usr/bin/env bash
# Packings from elsewhere (LAMMPS data, extended XYZ, a minimal HDF5 file) through `respond`:
# a malformed file is refused with exit 2 and a message naming the file and the line (or the
# HDF5 item) at fault, before any work and without writing --out; a well-formed one that is
# not in equilibrium at f_tol is refused until --relax relaxes it, then it responds.
source "$(dirname "$0")/lib/hostile.sh" "$@"

# The 108 sites of 3 x 3 x 3 FCC cells (rigid once relaxed) in a periodic cube of side 4.2378,
# shifted off the lattice by a quarter cell, jittered along x and given diameters 1.08 and 1 in
# turn: bidisperse, overlapping, not in equilibrium as written. Lines: "id diameter x y z".
L=4.2378
atoms() {
  awk -v L=$L 'BEGIN {
    split("0 0 0 0.5 0.5 0 0.5 0 0.5 0 0.5 0.5", b, " "); i = 0; a = L / 3
    for (cx = 0; cx < 3; cx++) for (cy = 0; cy < 3; cy++) for (cz = 0; cz < 3; cz++) for (k = 0; k < 4; k++) {
      i++
      printf "%d %s %.6f %.6f %.6f\n", i, (i % 2 ? "1.08" : "1.0"), (cx + b[3*k+1] + 0.25) * a + (i * 37 % 11 - 5) * 0.003,
             (cy + b[3*k+2] + 0.25) * a, (cz + b[3*k+3] + 0.25) * a
    }
  }'
}
data_file() {  # FILE: LAMMPS data, atom_style sphere
  {
    printf 'hand-made\n\n108 atoms\n1 atom types\n\n0 %s xlo xhi\n0 %s ylo yhi\n0 %s zlo zhi\n\nAtoms # sphere\n\n' $L $L $L
    atoms | while read -r i d x y z; do echo "$i 1 $d 1.0 $x $y $z"; done
  } > "$1"
}
xyz_file() {  # FILE: extended XYZ
  {
    echo 108
    echo "Lattice=\"$L 0 0 0 $L 0 0 0 $L\" Properties=species:S:1:pos:R:3:diameter:R:1 pbc=\"T T T\""
    atoms | while read -r i d x y z; do echo "X $x $y $z $d"; done
  } > "$1"
}

data_file good.data
xyz_file good.xyz
# Not in equilibrium as written: refused, then relaxed on request.
for f in good.data good.xyz; do
  gp "unrelaxed-$f" respond "$f" --depths 1 --out "r-$f.h5"
  expect_status "unrelaxed-$f" 2
  expect_err "unrelaxed-$f" "$f: the packing is not in equilibrium"
  absent "r-$f.h5"
  gp "relaxed-$f" respond "$f" --depths 1 --relax --out "r-$f.h5"
  expect_status "relaxed-$f" 0
  [[ -s r-$f.h5 ]] || fail "respond --relax $f wrote no response"
done

# Malformed: each refused naming file:line, nothing written.
# Atom 2 is on line 13 of the data file; particle 1 on line 3 and particle 3 on line 5 of the XYZ.
awk 'NR == 13 { $5 = "zero" } 1' good.data > number.data
awk 'NR == 13 { $3 = "-1.0" } 1' good.data > diameter.data
sed "6s/^0 $L xlo/0 4.5 xlo/" good.data > box.data
sed '$d' good.data > short.data
awk 'NR == 4 { $0 = $0 " 7" } 1' good.xyz > columns.xyz
sed "2s/0 0 0 $L\"/0 0 0 4.5\"/" good.xyz > cell.xyz
awk 'NR == 3 { split($0, first, " ") } NR == 5 { $2 = first[2]; $3 = first[3]; $4 = first[4] } 1' good.xyz > coincident.xyz
declare -A want=(
  [number.data]="number.data:13: 'zero' is not a number"
  [diameter.data]="diameter.data:13: diameter -1 is not positive"
  [box.data]="box.data: the box is not a cube"
  [short.data]="short.data: the Atoms section ends after 107 of 108"
  [columns.xyz]="columns.xyz:4: 6 columns"
  [cell.xyz]="cell.xyz:2: Lattice="
  [coincident.xyz]="coincident.xyz:5: the centre coincides with that of line 3"
)
for f in "${!want[@]}"; do
  gp "bad-$f" respond "$f" --depths 1 --relax --out "r-$f.h5"
  expect_status "bad-$f" 2
  expect_err "bad-$f" "${want[$f]}"
  absent "r-$f.h5"
done

# An HDF5 file that is neither a greenpack file nor a minimal packing names what it lacks.
if /usr/bin/python3 -c 'import h5py' 2> /dev/null; then
  /usr/bin/python3 - << 'PY' || fail "cannot write the HDF5 files"
import h5py, numpy as np
with h5py.File("nol.h5", "w") as f:
    f["positions"] = np.zeros((2, 3)); f["diameters"] = np.ones(2)
with h5py.File("rows.h5", "w") as f:
    f["positions"] = np.array([[0.5, 0.5, 0.5], [1.5, np.nan, 0.5]]); f["diameters"] = np.ones(2); f.attrs["L"] = 3.0
with h5py.File("shape.h5", "w") as f:
    f["positions"] = np.zeros((2, 2)); f["diameters"] = np.ones(2); f.attrs["L"] = 3.0
PY
  for f in nol rows shape; do gp "h5-$f" respond "$f.h5" --depths 1 --relax --out "r-$f.h5"; expect_status "h5-$f" 2; absent "r-$f.h5"; done
  expect_err h5-nol "nol.h5: no attribute L"
  expect_err h5-rows "rows.h5: row 2: coordinate nan is not finite"
  expect_err h5-shape "shape.h5"
  expect_err h5-shape "positions"
else
  note "no h5py: the minimal-HDF5 cases are left out"
fi
