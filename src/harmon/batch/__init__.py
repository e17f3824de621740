"""Retargeting whole datasets: one output folder per input, an index, resume, local processes or Ray."""

from harmon.batch.index import Index, Record
from harmon.batch.inputs import expand_inputs
from harmon.batch.runner import BatchResult, run_batch
from harmon.batch.tasks import BatchConfig, BatchOptions

__all__ = ["BatchConfig", "BatchOptions", "BatchResult", "Index", "Record", "expand_inputs", "run_batch"]
