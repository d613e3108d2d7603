"""drivevlm-sumo: the DriveVLM-RL experimental testbed on Eclipse SUMO."""

from gymnasium.envs.registration import register

__version__ = "0.1.0"

register(id="DriveVLMSumo-v0", entry_point="drivevlm_sumo.env:make_env")
