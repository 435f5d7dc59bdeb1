"""Collision checking with coal: world obstacles and the robot's own geometry."""

from .obstacles import Box, Capsule, ConvexMesh, Cylinder, Obstacle, Point, Polygon, Segment, Sphere
from .queries import Query
from .scene import Scene, SceneError, load_scene, parse_scene
from .world import CollisionWorld, DistanceResult, FixedCollisionWarning

__all__ = [
    "Box",
    "Capsule",
    "CollisionWorld",
    "ConvexMesh",
    "Cylinder",
    "DistanceResult",
    "FixedCollisionWarning",
    "Obstacle",
    "Point",
    "Polygon",
    "Query",
    "Scene",
    "SceneError",
    "Segment",
    "Sphere",
    "load_scene",
    "parse_scene",
]
