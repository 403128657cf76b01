"""motiongen: human motion capture in Python.

Read ASF/AMC and BVH files into clips (numpy arrays of values, positions and
rotations), recognise a clip's motion style with a trained discriminator, and
continue, splice or repair motion with the style generators.

    import motiongen
    clip = motiongen.load("35_01.amc")          # the ASF is found beside it
    clip.values                                 # frames x channels, float32 (a view)
    clip.positions()                            # frames x points x 3
    d = motiongen.Discriminator.load("styles.disc")
    d.recognize(clip).style                     # 'walk', or None: not in the database
    g = motiongen.Generator.load("walk.gen")
    motiongen.save(g.continue_(clip, 240), "longer.amc")

Errors are motiongen.Error (a ValueError) with .file, .line, .column and
.reason. The generator side (Generator, Bank, repair, run) loads libtorch on
first use; the rest does not.
"""

from ._core import Clip, Discriminator, Error, Recognizer, Skeleton, __version__, concat, load, load_many, render, save

# Generator, Bank and repair are left out: `import *` would load libtorch.
__all__ = [
    "Clip",
    "Discriminator",
    "Error",
    "Recognition",
    "Recognizer",
    "RunResult",
    "Skeleton",
    "concat",
    "load",
    "load_many",
    "render",
    "run",
    "save",
]


class _Fields:
    """Attributes over the fields of a dict (the CLI's JSON), with the dict at .fields."""

    def __init__(self, fields):
        self.fields = fields

    def __getattr__(self, name):
        try:
            return self.__dict__["fields"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __repr__(self):
        shown = ", ".join(f"{k}={self.fields[k]!r}" for k in self._shown if k in self.fields)
        return f"<motiongen.{type(self).__name__} {shown}>"


class Recognition(_Fields):
    """A discriminator's answer for one clip: the fields of `motiongen recognize --json`.

    style          the recognised style, or None when the rule says "not in the database"
    accepted       whether the rule accepts the clip as one of the styles
    nearest_style  the style the rule names, accepted or not
    rule           'calibrated' or 'paper'
    votes          {style: crucial-DOF votes summed over windows}
    distances      {style: mean per-cell DTW distance to its nearest template set}
    threshold      votes the named style needs
    windows        [{start, style, votes}] per window
    paper, calibrated, rig, unmapped_bones, static_bones, frames_read, frames_dropped
    """

    _shown = ("style", "accepted", "nearest_style", "rule")


class RunResult(_Fields):
    """The pipeline's result: the fields of `motiongen run --json`, and .output, the
    input clip followed by the new frames (None when nothing was generated)."""

    _shown = ("style", "accepted", "style_generated", "frames_generated")


def _recognize(self, clip, rule="calibrated", threads=1):
    """Recognises a clip (an AMC on the model's skeleton, or a clip of a mapped rig,
    retargeted first) and returns a Recognition."""
    return Recognition(self._recognize_fields(clip, rule, threads))


Discriminator._recognize_fields = Discriminator.recognize
Discriminator.recognize = _recognize


def _recognize_with_recognizer(self, clip):
    """Recognises a clip (on the training skeleton, or of a mapped rig) and returns a
    Recognition with the fields of `motiongen recognize --json`: method, scores, limit."""
    return Recognition(self._recognize_fields(clip))


Recognizer._recognize_fields = Recognizer.recognize
Recognizer.recognize = _recognize_with_recognizer

_GENERATOR = ("Generator", "Bank", "repair")


def __getattr__(name):
    # The generator side loads libtorch (about a second): only when it is used.
    if name in _GENERATOR:
        from . import _generator

        return getattr(_generator, name)
    raise AttributeError(f"module 'motiongen' has no attribute {name!r}")


def run(clip, discriminator, bank, frames, style="", asf="", threads=1):
    """The pipeline of `motiongen run`: recognise the clip file with the discriminator
    model (or recognizer) file, continue it for `frames` frames in its style with the
    generator of the bank folder (or always in `style`). `asf`: an AMC's skeleton (default:
    found beside it), or the ASF a rig is retargeted onto. Returns a RunResult."""
    from . import _generator

    fields = _generator.run(clip, discriminator, bank, frames, style, asf, threads)
    return RunResult(fields)
