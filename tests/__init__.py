# A package, so that pytest puts the repository root on the import path (rootdir-based
# "prepend" import mode): the tests import the packages figures and rules.
