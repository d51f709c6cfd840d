# Type stubs of rotviz.notebook (what Figure.svg, Figure.video and rotviz.interact return).
from typing import Any, Dict, Optional, Tuple

from . import Figure

class SVG:
    data: bytes
    size: Tuple[int, int]
    def __init__(self, data: bytes, size: Tuple[int, int]) -> None: ...
    def save(self, path: str) -> None: ...

class Video:
    data: bytes
    still: bytes
    size: Tuple[int, int]
    mime: str
    def __init__(self, data: bytes, still: bytes, size: Tuple[int, int],
                 mime: str = "video/mp4") -> None: ...
    def save(self, path: str) -> None: ...

class Interactive:
    figure: Figure
    without: Optional[str]
    controls: Dict[str, Any]
    image: Any
    message: Any
    widget: Any
    def __init__(self, widgets: Any, figure: Figure, names: Any, continuous: bool,
                 without: Optional[str] = None) -> None: ...
    def values(self) -> Dict[str, Any]: ...
