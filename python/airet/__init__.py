"""Airet from Python: the knowledge base, the reasoner, a pymdp-compatible active-inference
engine and behaviour trees, all running on Airet's C++ rooms (docs/python.md).

    import airet
    kb = airet.KnowledgeBase(["ontology", "worlds/airlab"])
    answer = airet.Reasoner(kb).reason(robot="Tiago2", task="pick", object="CerealBox1")
    agent = airet.Agent(A=A, B=B, C=C, D=D, policy_len=2)   # pymdp 0.0.7.1's Agent
"""
from ._core import (  # noqa: F401  (re-exported)
    Action,
    Answer,
    Diagnostic,
    Error,
    Factor,
    KnowledgeBase,
    KnowledgeError,
    Literal,
    ModelError,
    QueryError,
    Reasoner,
    Resource,
    TreeError,
    UnknownNameError,
    Violation,
    ambiguity,
    default_image_cache,
    risk,
    run_model_json,
    softmax,
    spm_log,
)
from .agent import Agent  # noqa: F401
from . import bt  # noqa: F401
from . import utils  # noqa: F401

__version__ = "0.1.0"
__all__ = [
    "Action", "Agent", "Answer", "Diagnostic", "Error", "Factor", "KnowledgeBase",
    "KnowledgeError", "Literal", "ModelError", "QueryError", "Reasoner", "Resource", "TreeError",
    "UnknownNameError", "Violation", "ambiguity", "bt", "default_image_cache", "risk",
    "run_model_json", "softmax", "spm_log", "utils",
]
