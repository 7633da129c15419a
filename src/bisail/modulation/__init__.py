"""Online bimanual motion modulation (BMM): search, compositional MCMC and coordination energies.

It imports no simulator and no reasoning: the scene and start state come from ``bisail.core.scene``,
the reward as a ``Reward`` callable."""

from bisail.modulation.config import METHOD_TITLES, METHODS, ModulationConfig, method_config
from bisail.modulation.energies import coordination_energy, coordination_error, coordination_residual
from bisail.modulation.sampler import LevelSampler
from bisail.modulation.search import Adaptation, Reward, adapt

__all__ = [
    "METHODS",
    "METHOD_TITLES",
    "Adaptation",
    "LevelSampler",
    "ModulationConfig",
    "Reward",
    "adapt",
    "coordination_energy",
    "coordination_error",
    "coordination_residual",
    "method_config",
]
