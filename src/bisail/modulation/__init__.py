"""Online bimanual motion modulation (BMM): search, compositional MCMC and coordination energies."""

from bisail.modulation.config import METHOD_TITLES, METHODS, ModulationConfig, method_config
from bisail.modulation.energies import coordination_energy, coordination_error, coordination_residual
from bisail.modulation.sampler import LevelSampler
from bisail.modulation.search import Adaptation, adapt

__all__ = [
    "METHODS",
    "METHOD_TITLES",
    "Adaptation",
    "LevelSampler",
    "ModulationConfig",
    "adapt",
    "coordination_energy",
    "coordination_error",
    "coordination_residual",
    "method_config",
]
