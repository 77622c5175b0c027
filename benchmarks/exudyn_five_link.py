"""An Exudyn model of a five-rod (5 x SS) suspension, for the benchmark only.

The wheel carrier is one Exudyn rigid body (Euler-parameter node) tied to
the ground by five ``DistanceConstraint`` s (the rods: chassis point to
carrier point, lengths from the design hardpoints; the steering rack is
locked, so the tie rod's chassis point is fixed) and a
``CoordinateConstraint`` on the carrier node's z displacement, whose offset
follows the wheel travel through the quasi-time of a load-stepped
``SolveStatic`` (one load step per travel point).  The carrier frame is the
data file's guided-body frame (origin at the wheel centre, world-aligned at
design), so its node position is the wheel centre.  Needs the ``[bench]``
extra (``pip install drake-susp[bench]``).
"""

from dataclasses import dataclass

import numpy as np

__all__ = ["ExudynFiveLink", "ExudynSweep"]


@dataclass
class ExudynSweep:
    """Carrier poses over the travel: ``travel`` (N,) [m], ``p`` (N,3)
    node (wheel-centre) positions [m], ``R`` (N,3,3) rotations."""
    travel: np.ndarray
    p: np.ndarray
    R: np.ndarray


class ExudynFiveLink:
    """The Exudyn system of a SuspensionSpec made of SS rods only."""

    def __init__(self, spec, tolerance=1e-13):
        import exudyn as exu
        from exudyn.itemInterface import SensorNode
        from exudyn.utilities import RigidBodyInertia
        self.exu = exu
        if any(l.type != "SS" for l in spec.links):
            raise ValueError("the Exudyn benchmark model takes SS rods only")
        g = spec.guided
        hp = spec.hardpoints
        self.SC = exu.SystemContainer()
        mbs = self.mbs = self.SC.AddSystem()
        ground = mbs.CreateGround()
        mass = sum(e.mass for e in g.mass_elements)
        inertia = RigidBodyInertia(mass=mass, inertiaTensor=np.diag([0.1, 0.1, 0.1]))
        body = mbs.CreateRigidBody(referencePosition=list(g.origin), inertia=inertia,
                                   nodeType=exu.NodeType.RotationEulerParameters,
                                   returnDict=True)
        self.node = body["nodeNumber"]
        for link in spec.links:
            A, G = hp[link.chassis[0]], hp[link.guided[0]]
            mbs.CreateDistanceConstraint(itemNumbers=[ground, body["bodyNumber"]],
                                         localPosition0=list(A),
                                         localPosition1=list(G - g.origin),
                                         distance=float(np.linalg.norm(G - A)), show=False)
        self._travel = np.zeros(2)

        def offset(mbs, t, itemNumber, lOffset):
            a, b = self._travel
            return a + (b - a) * t

        mbs.CreateCoordinateConstraint(itemNumbers=[None, self.node], coordinates=[None, 2],
                                       offsetUserFunction=offset, show=False)
        self.sensors = [mbs.AddSensor(SensorNode(
            nodeNumber=self.node, storeInternal=True, writeToFile=False,
            outputVariableType=v))
            for v in (exu.OutputVariableType.Position, exu.OutputVariableType.RotationMatrix)]
        mbs.Assemble()
        s = self.settings = exu.SimulationSettings()
        s.solutionSettings.writeSolutionToFile = False
        s.solutionSettings.sensorsWritePeriod = 0.0
        s.displayComputationTime = False
        s.displayStatistics = False
        s.linearSolverType = exu.LinearSolverType.EigenDense
        st = s.staticSolver
        st.verboseMode = 0
        st.newton.relativeTolerance = tolerance
        st.newton.absoluteTolerance = tolerance
        st.loadStepDuration = 1.0
        st.stabilizerODE2term = 0.0
        st.adaptiveStep = False

    def Sweep(self, travel):
        """One load-stepped SolveStatic through ``travel`` (equally spaced,
        N >= 2 values [m] of wheel-centre z above design): load step i of N
        sits at travel[i-1], the first step starting from the design pose."""
        travel = np.asarray(travel, float)
        n = len(travel)
        h = (travel[-1] - travel[0]) / (n - 1)
        # offset(t) = a + (b - a) t with t = i/n at step i  ->  travel[i-1]
        self._travel[:] = travel[0] - h, travel[0] - h + n * h
        self.settings.staticSolver.numberOfLoadSteps = n
        ok = self.exu.SolveStatic(self.mbs, self.settings, updateInitialValues=False)
        if not ok:
            raise RuntimeError("Exudyn SolveStatic did not converge")
        P = self.mbs.GetSensorStoredData(self.sensors[0])
        Q = self.mbs.GetSensorStoredData(self.sensors[1])
        P, Q = P[-n:], Q[-n:]
        return ExudynSweep(travel, P[:, 1:4].copy(), Q[:, 1:10].reshape(n, 3, 3).copy())
