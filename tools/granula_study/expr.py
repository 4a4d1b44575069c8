# SPDX-License-Identifier: MIT
"""A small, safe arithmetic evaluator for study files (no eval()).

Allowed: numbers, names, + - * / **, unary minus and plus, parentheses, the
functions sqrt, exp, log (natural), log10, abs, min, max, sin, cos, tan (radians),
and the constant pi.
Names are looked up in the mapping given to evaluate(). Arithmetic never
raises: as in IEEE arithmetic, x / 0 is +-inf, 0 / 0 and sqrt(-1) are nan,
log(0) is -inf. Standard library only, so that a study runs (and writes its
CSV) on a Python without numpy or matplotlib.

    >>> Expr("sqrt(ke_end / ke_start)").evaluate({"ke_end": 0.81, "ke_start": 1.0})
    0.9
"""
import ast
import math

NAN, INF = math.nan, math.inf


def _div(a, b):
    if b == 0:
        if a == 0 or math.isnan(a):
            return NAN
        return math.copysign(INF, a) * math.copysign(1.0, b)
    return a / b


def _pow(a, b):
    try:
        r = a ** b
    except OverflowError:
        return INF
    except ZeroDivisionError:  # 0 ** negative
        return INF
    return NAN if isinstance(r, complex) else float(r)


def _sqrt(x):
    return NAN if x < 0 else math.sqrt(x)


def _exp(x):
    try:
        return math.exp(x)
    except OverflowError:
        return INF


def _log(x):
    if x == 0:
        return -INF
    return NAN if x < 0 or math.isnan(x) else math.log(x)


def _log10(x):
    if x == 0:
        return -INF
    return NAN if x < 0 or math.isnan(x) else math.log10(x)


def _min(*args):
    return NAN if any(math.isnan(a) for a in args) else min(args)


def _max(*args):
    return NAN if any(math.isnan(a) for a in args) else max(args)


FUNCTIONS = {  # name: (function, number of arguments; -1: one or more)
    "sqrt": (_sqrt, 1),
    "exp": (_exp, 1),
    "log": (_log, 1),
    "log10": (_log10, 1),
    "abs": (abs, 1),
    "min": (_min, -1),
    "max": (_max, -1),
    # Angles in radians (a contact angle in degrees: cos(theta * pi / 180)).
    "sin": (lambda x: NAN if math.isinf(x) else math.sin(x), 1),
    "cos": (lambda x: NAN if math.isinf(x) else math.cos(x), 1),
    "tan": (lambda x: NAN if math.isinf(x) else math.tan(x), 1),
}
CONSTANTS = {"pi": math.pi}

_BINARY = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: _div,
    ast.Pow: _pow,
}
_SYMBOL = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**", ast.Mod: "%",
           ast.FloorDiv: "//", ast.MatMult: "@", ast.BitAnd: "&", ast.BitOr: "|", ast.BitXor: "^",
           ast.LShift: "<<", ast.RShift: ">>"}


class ExprError(ValueError):
    """A malformed expression or one that names something unknown."""


class Expr:
    """One parsed expression. `names` are the variables it reads."""

    def __init__(self, text):
        self.text = text
        try:
            tree = ast.parse(text.strip(), mode="eval")
        except SyntaxError as e:
            raise ExprError(f"cannot parse {text!r}: {e.msg}") from None
        self._tree = tree.body
        self.names = set()
        self._check(self._tree)

    def _check(self, node):
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise ExprError(f"{self.text!r}: only numbers are allowed, got {node.value!r}")
        elif isinstance(node, ast.Name):
            if node.id in FUNCTIONS:
                raise ExprError(f"{self.text!r}: {node.id} is a function; call it as {node.id}(...)")
            if node.id not in CONSTANTS:
                self.names.add(node.id)
        elif isinstance(node, ast.BinOp):
            if type(node.op) not in _BINARY:
                raise ExprError(f"{self.text!r}: operator {_SYMBOL.get(type(node.op), '?')} is not allowed; "
                                "use + - * / **")
            self._check(node.left)
            self._check(node.right)
        elif isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, (ast.USub, ast.UAdd)):
                raise ExprError(f"{self.text!r}: only unary - and + are allowed")
            self._check(node.operand)
        elif isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
                name = node.func.id if isinstance(node.func, ast.Name) else ast.unparse(node.func)
                raise ExprError(f"{self.text!r}: unknown function {name}; allowed: {', '.join(sorted(FUNCTIONS))}")
            if node.keywords:
                raise ExprError(f"{self.text!r}: {node.func.id}() takes no keyword arguments")
            arity = FUNCTIONS[node.func.id][1]
            if (arity > 0 and len(node.args) != arity) or (arity < 0 and not node.args):
                raise ExprError(f"{self.text!r}: {node.func.id}() takes "
                                f"{'one argument' if arity == 1 else 'at least one argument'}, got {len(node.args)}")
            for a in node.args:
                self._check(a)
        else:
            raise ExprError(f"{self.text!r}: {type(node).__name__} is not allowed; "
                            "only numbers, names, + - * / **, and sqrt exp log log10 abs min max sin cos tan pi")

    def evaluate(self, env):
        """The value (a float) for the variables in `env`. A name missing from
        env, or one that is not a number, raises ExprError."""
        return float(self._eval(self._tree, env))

    def _eval(self, node, env):
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, ast.Name):
            if node.id in CONSTANTS:
                return CONSTANTS[node.id]
            if node.id not in env:
                raise ExprError(f"{self.text!r}: unknown name {node.id}")
            value = env[node.id]
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ExprError(f"{self.text!r}: {node.id} is {value!r}, not a number")
            return float(value)
        if isinstance(node, ast.BinOp):
            a, b = self._eval(node.left, env), self._eval(node.right, env)
            try:
                return _BINARY[type(node.op)](a, b)
            except OverflowError:
                return INF
        if isinstance(node, ast.UnaryOp):
            operand = self._eval(node.operand, env)
            return -operand if isinstance(node.op, ast.USub) else operand
        # ast.Call, checked in _check
        args = [self._eval(a, env) for a in node.args]
        return FUNCTIONS[node.func.id][0](*args)
