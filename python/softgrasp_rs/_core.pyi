"""Type stubs of the compiled kernel ``softgrasp_rs._core``."""

import numpy as np
from numpy.typing import NDArray

__version__: str

def theta_max_closed_form(
    mu: NDArray[np.float64],
    arc_length: NDArray[np.float64],
    radius: float,
    model: str,
    asymmetric: bool = False,
) -> NDArray[np.float64]: ...
