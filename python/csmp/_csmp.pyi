# Type stubs of csmp's binding module (python/module.cpp). Use the csmp package, which wraps it.
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

class Message:
    severity: str  # 'error', 'warning' or 'note'
    file: str
    line: int
    column: int
    message: str
    card: str
    formatted: str

class DataValue:
    name: str
    kind: str  # 'PARAMETER', 'CONSTANT' or 'INCON'
    value: float
    values: List[float]
    file: str
    line: int
    column: int

class RangeValue:
    name: str
    min: float
    min_time: float
    max: float
    max_time: float

class Run:
    number: int
    title: str
    family: str
    method: str
    names: List[str]
    printed: int
    stairs: List[str]
    time: npt.NDArray[np.float64]
    values: npt.NDArray[np.float64]  # (rows, names)
    print_row: npt.NDArray[np.bool_]
    output_row: npt.NDArray[np.bool_]
    finish_variable: str
    finish_value: float
    end_time: float
    ranges: List[RangeValue]
    steps: int
    rejected: int
    passes: int
    milliseconds: float
    def column(self, name: str) -> npt.NDArray[np.float64]: ...

class Result:
    status: str
    exit_code: int
    runs: List[Run]
    messages: List[Message]
    failure: Optional[Message]
    listing: str
    csv: str
    interrupted_at: str

class CancelToken:
    def __init__(self) -> None: ...
    def cancel(self) -> None: ...
    @property
    def cancelled(self) -> bool: ...

class Model:
    ok: bool
    file: str
    messages: List[Message]
    run_count: int
    parameters: List[DataValue]
    sort_listing: str
    print_variables: List[str]
    range_variables: List[str]
    compiled: Dict[str, object]
    def messages_text(self, notes: bool = ...) -> str: ...
    def run(self, set: Dict[str, float] = ..., listing: bool = ..., locate_finish: bool = ...,
            loop_budget: Optional[int] = ...,
            cancel: Optional[CancelToken] = ...) -> Result: ...
    def evaluate(self, name: str, args: Sequence[float]) -> float: ...

def translate(text: str, file: str, files: Dict[str, str], read_disk: bool, fortran: bool,
              set: Dict[str, float], compile: bool, compile_cache: str,
              max_steps: Optional[float], loop_budget: Optional[int]) -> Model: ...
def load(path: str, fortran: bool, set: Dict[str, float], compile: bool, compile_cache: str,
         max_steps: Optional[float], loop_budget: Optional[int]) -> Model: ...
def plan(axes: List[str], samples: int, seed: int,
         max_cases: int) -> Tuple[List[str], npt.NDArray[np.float64]]: ...
def sweep_table(model: Model, names: List[str], cases: npt.ArrayLike, first: int, last: int,
                jobs: int, cancel: Optional[CancelToken] = ...) -> Dict[str, object]: ...
def read_deck(path: str, max_cards: int) -> Optional[Tuple[str, Dict[str, str]]]: ...

included_cards: int
def load_native_module(path: str) -> str: ...
