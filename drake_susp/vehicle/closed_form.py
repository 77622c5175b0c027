"""The paper's closed-form mass [M], elasticity [C] and damping [B] matrices.

Kunchev & Pavlov give [M1], [C1], [B1] for Fig. 1 entry by entry, the
combined 7x7 tables for Figs. 2 and 3 (cells marked II and III) and the
bordered matrices M4/C4/B4, M5/C5/B5 and M6/C6/B6 whose cells "M1", "C1",
"B1" repeat the base scheme. This module types those tables in, in the
paper's coordinate order, 1-based indices as printed, independent of Drake.

Assumptions of the paper (hold for the Drake models when H = 0, Hd = 0 and
Hd1..N = 0, and the elastic stiffness is used): small angles, kinetic energy
from the vertical velocity components only (Figs. 1-5), linear springs and
dampers, no gravity / preload (geometric) stiffness.

Where the printed text is garbled or inconsistent, the entry is derived from
the energies (T, Pi, R of eqs. 69-71 and 104-106) and marked "DERIVED" below:

  * C1(1,3): row 1 prints 2cgzLf - 2cgz(Lb - Lkb), column 1 of row 3 prints
    2cgzLf - 2cgz(Lb + Lkb). The rear contact (eq. 57) lies at Lb + Lkb
    behind the CG, so (Lb + Lkb) is used.
  * Fig. 2 rows/columns 6-7 of C: the II cells are partly lost; derived from
    Pi with transverse rear arms (tyre at bkb, spring at Lcb, bar link at
    Lsb, like the front): C(6,6) = C(7,7) = crbLcb^2 + cgz bkb^2 +
    csbLsb^2, C(6,7) = +csbLsb^2 (the bar deflection is Lsb(phi3 + phi4) as
    Lsf(phi1 + phi2) in eq. 64), C(6,1) = -cgz bkb, C(7,1) = +cgz bkb.
    The transition matrices (76)-(77) print a rotation about y for Fig. 2;
    eq. (79)-(80) and the M table use phi3, phi4 about x, which is used.
  * Fig. 3: coordinate order (z0, phi0, psi0, phi1, phi2, phi3, z3) from eq.
    (75) and the III cells (M(1,7) = mgr, M(2,6) = Jgrx, B(6,6) = 2 brb
    Lcb^2, B(7,7) = 2 brb). C rows 6-7: only C(6,2) = 2cgz bkb^2 is legible;
    the rest is derived from Pi with springs at +-Lcb and contacts at +-bkb
    from the centre plane. The anti-roll bar on the beam is the equivalent
    spring whose deflection is the difference of the two link-end
    displacements, -2 Lsb phi3, so it adds 4 csb Lsb^2 to C(6,6).
    "2Jpx", "2Jpy" and "2m" in the III cells are read 2Jpxf, 2Jpyf, 2mp.
  * M4: "C(9,9) = 4cdbde^2" is read 4 cde bd^2. zd, phid, psid are relative
    to the body and zd is positive DOWN (eq. 83: Hd - zd), so M4(1,8) = -md.
  * M5: row 1 prints M(1,3) = M1 + md1Ld1 + md2Ld1 + md3Ld2, column 1 of row 3
    prints ... - md3Ld2; seat 3 is the rear seat at x = -Ldb (M5(3,10) =
    +md3Ld2), so the minus sign is used. Ld1 = Ldf, Ld2 = Ldb. Seat i sits at
    y = +bdi (left) or -bdi (right) as the layout says (paper: seat 1 left,
    seats 2 and 3 right); zdi is positive down (eqs. 86-88).
  * M6 / C6: the printed tables mark the 7x7 block "M1" / "C1", but the
    energies (104)-(105) also contain
      - 1/2 mp (y0' + H phi0' -+ L theta0' -+ yi')^2 for each arm, adding
        4 mp H^2 to M(2,2) (zero when H = 0), and
      - 1/2 cgy (lateral contact displacement)^2 with the contact at
        (H + Rk) below the body CG and Rk below the arm axis, adding
        2cgy(H+Rkf)^2 + 2cgy(H+Rkb)^2 to C(2,2), cgy(H+Rk)Rk to C(2,4..7)
        and cgy Rk^2 to C(4,4)..C(7,7).
    These DERIVED terms are included.
  * M6(9,9): eq. (104) keeps only the lateral velocity of the arm CGs in yaw.
    A yawing body also moves the arm CGs longitudinally by (b + Lmp) theta0',
    so we add 2mp(bf + Lmpf)^2 + 2mp(bb + Lmpb)^2 (DERIVED correction; it
    does not depend on H and is about 3.2 % of M(9,9) for the shipped car).

Units: SI; rows/columns follow ``params.paper_coordinates`` (Fig. 5: seats appended).
"""

from dataclasses import dataclass, field

import numpy as np

from drake_susp.vehicle.params import paper_coordinates, seat_position

__all__ = [
    "ClosedFormMatrices",
    "ClosedFormCheck",
    "closed_form_matrices",
    "paper_assumption_parameters",
    "compare_with_closed_form",
    "quarter_car_frequencies",
    "VERTICAL_OFFSET_KEYS",
]


@dataclass
class ClosedFormMatrices:
    """M [kg, kg m, kg m^2], C [N/m, N, N m], B [N s/m, ...], paper order."""

    M: np.ndarray
    C: np.ndarray
    B: np.ndarray
    coordinates: tuple


class _Sym:
    """1-based symmetric matrix builder: s[i, j] = value sets both cells."""

    def __init__(self, n):
        self.a = np.zeros((n, n))

    def __setitem__(self, ij, value):
        i, j = ij
        self.a[i - 1, j - 1] = value
        self.a[j - 1, i - 1] = value

    def __getitem__(self, ij):
        i, j = ij
        return self.a[i - 1, j - 1]

    def add(self, i, j, value):
        self[i, j] = self[i, j] + value

    def grow(self, n):
        b = np.zeros((n, n))
        k = self.a.shape[0]
        b[:k, :k] = self.a
        self.a = b
        return self


def _fig1(p):
    """[M1], [C1], [B1] as printed (eqs. 69-71; C1(1,3) DERIVED, see above)."""
    m0, mp = p["m0"], p["mp"]
    J0x, J0y, Jpxf, Jpyf, Jpxb, Jpyb = (p[k] for k in ("J0x", "J0y", "Jpxf", "Jpyf", "Jpxb",
                                                       "Jpyb"))
    Lf, Lb, bf, bb, Lmpf, Lmpb = (p[k] for k in ("Lf", "Lb", "bf", "bb", "Lmpf", "Lmpb"))
    bkf, bkb, Lkb = p["bkf"], p["bkb"], p["Lkb"]
    cgz, crf, crb, csf, csb = p["cgz"], p["crf"], p["crb"], p["csf"], p["csb"]
    Lcf, Lcb, Lsf, Lsb = p["Lcf"], p["Lcb"], p["Lsf"], p["Lsb"]
    M = _Sym(7)
    M[1, 1] = m0 + 4 * mp
    M[1, 2] = 0.0
    M[1, 3] = 2 * mp * Lf - 2 * mp * (Lmpb + Lb)
    M[1, 4] = -mp * Lmpf
    M[1, 5] = mp * Lmpf
    M[1, 6] = -mp * Lmpb
    M[1, 7] = -mp * Lmpb
    M[2, 2] = J0x + 2 * Jpxf + 2 * Jpxb + 2 * mp * bb ** 2 + 2 * mp * (Lmpf + bf) ** 2
    M[2, 3] = 0.0
    M[2, 4] = Jpxf + mp * Lmpf * (Lmpf + bf)
    M[2, 5] = Jpxf + mp * Lmpf * (Lmpf + bf)
    M[2, 6] = mp * bb * Lmpb
    M[2, 7] = -mp * bb * Lmpb
    M[3, 3] = J0y + 2 * Jpyb + 2 * Jpyf + 2 * mp * Lf ** 2 + 2 * mp * (Lmpb + Lb) ** 2
    M[3, 4] = -mp * Lf * Lmpf
    M[3, 5] = mp * Lf * Lmpf
    M[3, 6] = Jpyb + mp * Lmpb * (Lmpb + Lb)
    M[3, 7] = Jpyb + mp * Lmpb * (Lmpb + Lb)
    M[4, 4] = Jpxf + mp * Lmpf ** 2
    M[5, 5] = Jpxf + mp * Lmpf ** 2
    M[6, 6] = Jpyb + mp * Lmpb ** 2
    M[7, 7] = Jpyb + mp * Lmpb ** 2

    C = _Sym(7)
    C[1, 1] = 4 * cgz
    C[1, 3] = 2 * cgz * Lf - 2 * cgz * (Lb + Lkb)          # DERIVED sign, see module doc
    C[1, 4] = -cgz * bkf
    C[1, 5] = cgz * bkf
    C[1, 6] = -cgz * Lkb
    C[1, 7] = -cgz * Lkb
    C[2, 2] = 2 * cgz * (bf + bkf) ** 2 + 2 * cgz * (bb + bkb) ** 2
    C[2, 4] = cgz * bkf * (bf + bkf)
    C[2, 5] = cgz * bkf * (bf + bkf)
    C[2, 6] = cgz * Lkb * (bb + bkb)
    C[2, 7] = -cgz * Lkb * (bb + bkb)
    C[3, 3] = 2 * cgz * Lf ** 2 + 2 * cgz * (Lb + Lkb) ** 2
    C[3, 4] = -cgz * bkf * Lf
    C[3, 5] = cgz * bkf * Lf
    C[3, 6] = cgz * Lkb * (Lb + Lkb)
    C[3, 7] = cgz * Lkb * (Lb + Lkb)
    C[4, 4] = crf * Lcf ** 2 + cgz * bkf ** 2 + csf * Lsf ** 2
    C[4, 5] = csf * Lsf ** 2
    C[5, 5] = crf * Lcf ** 2 + cgz * bkf ** 2 + csf * Lsf ** 2
    C[6, 6] = crb * Lcb ** 2 + cgz * Lkb ** 2 + csb * Lsb ** 2
    C[6, 7] = -csb * Lsb ** 2
    C[7, 7] = crb * Lcb ** 2 + cgz * Lkb ** 2 + csb * Lsb ** 2

    B = _Sym(7)
    B[4, 4] = p["betarf"] * Lcf ** 2
    B[5, 5] = p["betarf"] * Lcf ** 2
    B[6, 6] = p["betarb"] * Lcb ** 2
    B[7, 7] = p["betarb"] * Lcb ** 2
    return M, C, B


def _fig2(p):
    """Combined table, cells II (rear transverse arms)."""
    M, C, B = _fig1({**p, "Lkb": 0.0})
    mp, Lf, Lb, bb, Lmpb = p["mp"], p["Lf"], p["Lb"], p["bb"], p["Lmpb"]
    bf, Lmpf, bkb, cgz = p["bf"], p["Lmpf"], p["bkb"], p["cgz"]
    Jpxb, Jpyb = p["Jpxb"], p["Jpyb"]
    M[1, 3] = 2 * mp * Lf - 2 * mp * Lb
    M[1, 6] = -mp * Lmpb
    M[1, 7] = mp * Lmpb
    M[2, 2] = (p["J0x"] + 2 * p["Jpxf"] + 2 * Jpxb + 2 * mp * (Lmpf + bf) ** 2
               + 2 * mp * (Lmpb + bb) ** 2)
    M[2, 6] = Jpxb + mp * Lmpb * (Lmpb + bb)
    M[2, 7] = Jpxb + mp * Lmpb * (Lmpb + bb)
    M[3, 3] = p["J0y"] + 2 * Jpyb + 2 * p["Jpyf"] + 2 * mp * Lf ** 2 + 2 * mp * Lb ** 2
    M[3, 6] = mp * Lb * Lmpb
    M[3, 7] = -mp * Lb * Lmpb
    M[6, 6] = Jpxb + mp * Lmpb ** 2
    M[7, 7] = Jpxb + mp * Lmpb ** 2
    M[6, 7] = 0.0

    C[1, 3] = 2 * cgz * Lf - 2 * cgz * Lb
    C[1, 6] = -cgz * bkb                                      # DERIVED
    C[1, 7] = cgz * bkb                                       # DERIVED
    C[2, 2] = 2 * cgz * (p["bf"] + p["bkf"]) ** 2 + 2 * cgz * (bb + bkb) ** 2
    C[2, 6] = cgz * bkb * (bb + bkb)
    C[2, 7] = cgz * bkb * (bb + bkb)
    C[3, 3] = 2 * cgz * Lf ** 2 + 2 * cgz * Lb ** 2
    C[3, 6] = cgz * bkb * Lb
    C[3, 7] = -cgz * bkb * Lb
    rear = p["crb"] * p["Lcb"] ** 2 + cgz * bkb ** 2 + p["csb"] * p["Lsb"] ** 2
    C[6, 6] = rear                                            # DERIVED
    C[7, 7] = rear                                            # DERIVED
    C[6, 7] = p["csb"] * p["Lsb"] ** 2                        # DERIVED
    return M, C, B


def _fig3(p):
    """Combined table, cells III (rear rigid beam); q6 = phi3, q7 = z3."""
    M, C, B = _fig1({**p, "Lkb": 0.0, "bb": 0.0, "Lmpb": 0.0, "Jpxb": 0.0, "Jpyb": 0.0})
    mp, mgr, Lf, Lb, bf, Lmpf = p["mp"], p["mgr"], p["Lf"], p["Lb"], p["bf"], p["Lmpf"]
    Jgrx, Jgry, bkb, cgz = p["Jgrx"], p["Jgry"], p["bkb"], p["cgz"]
    M[1, 1] = p["m0"] + 2 * mp + mgr
    M[1, 3] = 2 * mp * Lf - mgr * Lb
    M[1, 6] = 0.0
    M[1, 7] = mgr
    M[2, 2] = p["J0x"] + 2 * p["Jpxf"] + Jgrx + 2 * mp * (Lmpf + bf) ** 2
    M[2, 6] = Jgrx
    M[2, 7] = 0.0
    M[3, 3] = p["J0y"] + 2 * p["Jpyf"] + Jgry + 2 * mp * Lf ** 2 + mgr * Lb ** 2
    M[3, 6] = 0.0
    M[3, 7] = -mgr * Lb
    M[6, 6] = Jgrx
    M[7, 7] = mgr
    M[6, 7] = 0.0

    C[1, 3] = 2 * cgz * Lf - 2 * cgz * Lb
    C[1, 6] = 0.0
    C[1, 7] = 2 * cgz                                         # DERIVED
    C[2, 2] = 2 * cgz * (bf + p["bkf"]) ** 2 + 2 * cgz * bkb ** 2
    C[2, 6] = 2 * cgz * bkb ** 2
    C[2, 7] = 0.0
    C[3, 3] = 2 * cgz * Lf ** 2 + 2 * cgz * Lb ** 2
    C[3, 6] = 0.0
    C[3, 7] = -2 * cgz * Lb                                   # DERIVED
    C[6, 6] = 2 * p["crb"] * p["Lcb"] ** 2 + 2 * cgz * bkb ** 2 + 4 * p["csb"] * p["Lsb"] ** 2
    C[7, 7] = 2 * p["crb"] + 2 * cgz                          # DERIVED
    C[6, 7] = 0.0
    B[6, 6] = 2 * p["betarb"] * p["Lcb"] ** 2
    B[7, 7] = 2 * p["betarb"]
    return M, C, B


def _fig4(p):
    """Bordered M4, C4, B4 (power unit); rows/columns 8-10 = zd, phid, psid."""
    M, C, B = (s.grow(10) for s in _fig1(p))
    md, Jd, Ld = p["md"], p["Jd"], p["Ld"]
    M.add(1, 1, md)
    M.add(1, 3, md * Ld)
    M[1, 8] = -md
    M.add(2, 2, Jd)
    M[2, 9] = Jd
    M.add(3, 3, Jd + md * Ld ** 2)
    M[3, 8] = -md * Ld
    M[3, 10] = Jd
    M[8, 8] = md
    M[9, 9] = Jd
    M[10, 10] = Jd
    C[8, 8] = 4 * p["cde"]
    C[9, 9] = 4 * p["cde"] * p["bd"] ** 2
    C[10, 10] = 4 * p["cde"] * p["ld"] ** 2
    B[8, 8] = 4 * p["betade"]
    B[9, 9] = 4 * p["betade"] * p["bd"] ** 2
    B[10, 10] = 4 * p["betade"] * p["ld"] ** 2
    return M, C, B


def _fig5(p, seats):
    """Bordered M5, C5, B5; one row/column per seat (8, 9, 10, ...)."""
    n = 7 + len(seats)
    M, C, B = (s.grow(n) for s in _fig1(p))
    for i, s in enumerate(seats, start=1):
        x, y = seat_position(p, s)
        m, J, k = s["md"], s["Jd"], 7 + i
        M.add(1, 1, m)
        M.add(1, 2, m * y)
        M.add(1, 3, m * x)
        M.add(2, 2, J + m * y ** 2)
        M.add(2, 3, m * x * y)
        M.add(3, 3, J + m * x ** 2)
        M[1, k] = -m
        M[2, k] = -m * y
        M[3, k] = -m * x
        M[k, k] = m
        C[k, k] = s["cd"]
        B[k, k] = s["betad"]
    return M, C, B


def _fig6(p):
    """Bordered M6, C6, B6 (bushings, lateral and yaw); rows 8-17 =
    y0, theta0, z1..z4, y1..y4."""
    M, C, B = (s.grow(17) for s in _fig2(p))
    mp, H, Lf, Lb = p["mp"], p["H"], p["Lf"], p["Lb"]
    bf, bb, Lmpf, Lmpb, bkf, bkb = p["bf"], p["bb"], p["Lmpf"], p["Lmpb"], p["bkf"], p["bkb"]
    Rkf, Rkb = p["Rkf"], p["Rkb"]
    cgz, cgy, ct = p["cgz"], p["cgy"], p["ct"]
    crf, crb, csf, csb = p["crf"], p["crb"], p["csf"], p["csb"]
    Lcf, Lcb, Lsf, Lsb = p["Lcf"], p["Lcb"], p["Lsf"], p["Lsb"]
    brf, brb = p["betarf"], p["betarb"]
    Y0, TH, Z1, Y1 = 8, 9, 10, 14
    sgn = (-1.0, 1.0, -1.0, 1.0)                  # corners 1..4: right, left, right, left
    xs = (-Lf, -Lf, Lb, Lb)                       # lateral velocity per theta0'
    # --- M6: printed bordered cells
    M[Y0, Y0] = p["m0"] + 4 * mp
    M[2, Y0] = 4 * mp * H
    M[Y0, TH] = -2 * mp * Lf + 2 * mp * Lb
    M[TH, TH] = (p["J0z"] + 2 * p["Jpzf"] + 2 * p["Jpzb"] + 2 * mp * Lf ** 2
                 + 2 * mp * Lb ** 2)
    M[2, TH] = -2 * mp * H * Lf + 2 * mp * H * Lb
    for k in range(4):
        M[Z1 + k, Z1 + k] = mp
        M[1, Z1 + k] = mp
        M[Y1 + k, Y1 + k] = mp
        M[Y0, Y1 + k] = sgn[k] * mp
        M[2, Y1 + k] = sgn[k] * mp * H
        M[TH, Y1 + k] = sgn[k] * xs[k] * mp
    M[2, Z1 + 0] = -mp * (Lmpf + bf)
    M[2, Z1 + 1] = mp * (Lmpf + bf)
    M[2, Z1 + 2] = -mp * (Lmpb + bb)
    M[2, Z1 + 3] = mp * (Lmpb + bb)
    M[3, Z1 + 0] = mp * Lf
    M[3, Z1 + 1] = mp * Lf
    M[3, Z1 + 2] = -mp * Lb
    M[3, Z1 + 3] = -mp * Lb
    M[4, Z1 + 0] = -mp * Lmpf
    M[5, Z1 + 1] = mp * Lmpf
    M[6, Z1 + 2] = -mp * Lmpb
    M[7, Z1 + 3] = mp * Lmpb
    # --- M6: DERIVED from eq. (104) and the yaw correction (module doc)
    M.add(2, 2, 4 * mp * H ** 2)
    M.add(TH, TH, 2 * mp * (bf + Lmpf) ** 2 + 2 * mp * (bb + Lmpb) ** 2)

    # --- C6: printed bordered cells
    for k in range(4):
        C[1, Z1 + k] = cgz
    C[2, Y0] = 2 * cgy * (H + Rkf) + 2 * cgy * (H + Rkb)
    C[2, TH] = -2 * cgy * Lf * (H + Rkf) + 2 * cgy * Lb * (H + Rkb)
    C[2, Z1 + 0] = -cgz * (bf + bkf)
    C[2, Z1 + 1] = cgz * (bf + bkf)
    C[2, Z1 + 2] = -cgz * (bb + bkb)
    C[2, Z1 + 3] = cgz * (bb + bkb)
    C[2, Y1 + 0] = -cgy * (H + Rkf)
    C[2, Y1 + 1] = cgy * (H + Rkf)
    C[2, Y1 + 2] = -cgy * (H + Rkb)
    C[2, Y1 + 3] = cgy * (H + Rkb)
    C[3, Z1 + 0] = cgz * Lf
    C[3, Z1 + 1] = cgz * Lf
    C[3, Z1 + 2] = -cgz * Lb
    C[3, Z1 + 3] = -cgz * Lb
    C[4, Y0] = cgy * Rkf
    C[4, TH] = -cgy * Lf * Rkf
    C[4, Z1 + 0] = -crf * Lcf - cgz * bkf - csf * Lsf
    C[4, Z1 + 1] = csf * Lsf
    C[4, Y1 + 0] = -cgy * Rkf
    C[5, Y0] = cgy * Rkf
    C[5, TH] = -cgy * Lf * Rkf
    C[5, Z1 + 0] = -csf * Lsf
    C[5, Z1 + 1] = crf * Lcf + cgz * bkf + csf * Lsf
    C[5, Y1 + 1] = cgy * Rkf
    C[6, Y0] = cgy * Rkb
    C[6, TH] = cgy * Lb * Rkb
    C[6, Z1 + 2] = -crb * Lcb - cgz * bkb - csb * Lsb
    C[6, Z1 + 3] = csb * Lsb
    C[6, Y1 + 2] = -cgy * Rkb
    C[7, Y0] = cgy * Rkb
    C[7, TH] = cgy * Lb * Rkb
    C[7, Z1 + 2] = -csb * Lsb
    C[7, Z1 + 3] = crb * Lcb + cgz * bkb + csb * Lsb
    C[7, Y1 + 3] = cgy * Rkb
    C[Y0, Y0] = 4 * cgy
    C[Y0, TH] = -2 * cgy * Lf + 2 * cgy * Lb
    C[TH, TH] = 2 * cgy * Lf ** 2 + 2 * cgy * Lb ** 2
    for k in range(4):
        C[Y0, Y1 + k] = sgn[k] * cgy
        C[TH, Y1 + k] = sgn[k] * xs[k] * cgy
        C[Y1 + k, Y1 + k] = cgy + ct
    C[Z1 + 0, Z1 + 0] = crf + cgz + csf + ct
    C[Z1 + 1, Z1 + 1] = crf + cgz + csf + ct
    C[Z1 + 0, Z1 + 1] = -csf
    C[Z1 + 2, Z1 + 2] = crb + cgz + csb + ct
    C[Z1 + 3, Z1 + 3] = crb + cgz + csb + ct
    C[Z1 + 2, Z1 + 3] = -csb
    # --- C6: DERIVED from eq. (105) (lateral tyre terms in the 7x7 block)
    C.add(2, 2, 2 * cgy * (H + Rkf) ** 2 + 2 * cgy * (H + Rkb) ** 2)
    for j, (hk, rk) in zip((4, 5, 6, 7), ((H + Rkf, Rkf),) * 2 + ((H + Rkb, Rkb),) * 2):
        C.add(2, j, cgy * hk * rk)
        C.add(j, j, cgy * rk ** 2)

    # --- B6: printed bordered cells
    B[4, Z1 + 0] = -brf * Lcf
    B[5, Z1 + 1] = brf * Lcf
    B[6, Z1 + 2] = -brb * Lcb
    B[7, Z1 + 3] = brb * Lcb
    B[Z1 + 0, Z1 + 0] = brf
    B[Z1 + 1, Z1 + 1] = brf
    B[Z1 + 2, Z1 + 2] = brb
    B[Z1 + 3, Z1 + 3] = brb
    return M, C, B


def _quarter(p):
    M = np.diag([p["m_s"], p["m_u"]])
    C = np.array([[p["k_s"], -p["k_s"]], [-p["k_s"], p["k_s"] + p["k_t"]]])
    B = np.array([[p["c_s"], -p["c_s"]], [-p["c_s"], p["c_s"] + p["c_t"]]])
    return M, C, B


def closed_form_matrices(params):
    """The paper's [M], [C], [B] for the scheme of ``params`` (paper order)."""
    p, scheme = params.values, params.scheme
    coords = paper_coordinates(params)
    if scheme == "quarter_car":
        M, C, B = _quarter(p)
        return ClosedFormMatrices(M, C, B, coords)
    if scheme == "kunchev_fig5":
        mats = _fig5(p, params.seats)
    else:
        mats = {"kunchev_fig1": _fig1, "kunchev_fig2": _fig2, "kunchev_fig3": _fig3,
                "kunchev_fig4": _fig4, "kunchev_fig6": _fig6}[scheme](p)
    M, C, B = (m.a.copy() for m in mats)
    return ClosedFormMatrices(M, C, B, coords)


VERTICAL_OFFSET_KEYS = ("H", "Hd")


def paper_assumption_parameters(params):
    """A copy with the vertical offsets H, Hd and Hd1..N set to zero: the arm
    pivots and arm CGs, power unit and seat CGs at the sprung-CG height, where
    the paper's "vertical velocity only" kinetic energy is exact."""
    zero = {k: 0.0 for k in VERTICAL_OFFSET_KEYS if k in params.values}
    for i in range(1, len(params.seats) + 1):
        zero[f"Hd{i}"] = 0.0
    return params.replace(**zero) if zero else params


@dataclass
class ClosedFormCheck:
    """Entry-by-entry comparison of Drake matrices with the closed form.

    Attributes:
        max_rel: matrix name ('M', 'K', 'B') -> max |Drake - closed| / max
            |closed| over the matrix (dimensionless).
        differences: list of (matrix, row name, column name, drake value,
            closed-form value, difference) for entries whose difference
            exceeds ``tol`` * max |closed| (upper triangle only).
        tol: the relative tolerance used.
        stiffness: which Drake stiffness was compared ('K_elastic').
        note: free text (e.g. the parameter configuration).
    """

    max_rel: dict
    differences: list = field(default_factory=list)
    tol: float = 1e-9
    stiffness: str = "K_elastic"
    note: str = ""

    @property
    def passed(self):
        return all(v <= self.tol for v in self.max_rel.values())


def compare_with_closed_form(coordinates, M, K, B, closed, tol=1e-9, note=""):
    """Compare (M, K, B) with a ClosedFormMatrices entry by entry."""
    max_rel, diffs = {}, []
    for name, D, Cf in (("M", M, closed.M), ("K", K, closed.C), ("B", B, closed.B)):
        scale = float(np.max(np.abs(Cf)))
        if scale == 0.0:
            scale = max(float(np.max(np.abs(D))), 1.0)
        err = np.abs(np.asarray(D) - Cf)
        max_rel[name] = float(np.max(err)) / scale
        for i, j in zip(*np.nonzero(err > tol * scale)):
            if j >= i:
                diffs.append((name, coordinates[i], coordinates[j], float(D[i, j]),
                              float(Cf[i, j]), float(D[i, j] - Cf[i, j])))
    return ClosedFormCheck(max_rel, diffs, tol, "K_elastic", note)


def quarter_car_frequencies(m_s, m_u, k_s, k_t):
    """Undamped natural frequencies [Hz] of the two-mass quarter car (closed form):
    omega^2 = (a -+ sqrt(a^2 - 4 k_s k_t / (m_s m_u))) / 2,
    a = k_s/m_s + (k_s + k_t)/m_u."""
    a = k_s / m_s + (k_s + k_t) / m_u
    d = np.sqrt(a * a - 4.0 * k_s * k_t / (m_s * m_u))
    # Stable forms for both roots (avoid cancellation in the small one).
    w2_hi = 0.5 * (a + d)
    w2_lo = (k_s * k_t / (m_s * m_u)) / w2_hi
    return np.sqrt(np.array([w2_lo, w2_hi])) / (2.0 * np.pi)
