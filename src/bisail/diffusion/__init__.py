"""Noise schedule, denoiser networks, training loop and samplers."""

from bisail.diffusion.configuration_bmp import BMPConfig
from bisail.diffusion.denoiser import Denoiser
from bisail.diffusion.prior import MotionPrior, PriorSample
from bisail.diffusion.schedule import NoiseSchedule, ScheduleConfig

__all__ = ["BMPConfig", "Denoiser", "MotionPrior", "NoiseSchedule", "PriorSample", "ScheduleConfig"]
