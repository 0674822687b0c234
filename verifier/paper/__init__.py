"""The paper's Sections 2-3 made executable, one function per definition.

* :mod:`.grid`: the infinite grid P x P, its 8 point symmetries, distances (Section 2);
* :mod:`.configuration`: configurations (finite multisets of nodes), parsing, ASCII;
* :mod:`.definitions`: the definitions of Sections 2-3 (radius, min-max nodes V_M, MEDs,
  the intersection rectangle, G_M and its kinds, the conditions of Lemma 8, ...);
* :mod:`.symmetry`: automorphisms, partitive ones (Definition 14), views, canonical forms;
* :mod:`.classes`: the classes I1-I4 of Section 4 and the set U of Corollaries 2-4;
* :mod:`.analysis`: ``analyze`` and ``picture``, everything the paper says of one
  configuration;
* :mod:`.enumeration`: every configuration of a B x B box once up to the grid's
  automorphisms (the bounded universe of both checkers).

Imports nothing of the project: every other package builds on this one.
"""
