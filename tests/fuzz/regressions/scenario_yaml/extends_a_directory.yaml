#
extends: /