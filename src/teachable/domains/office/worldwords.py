"""The words of the random part of a generated office world (teachable.domains.office.worldgen).

None of them is a word of the core entities or the dialogs, so that "the soda", "the garbage",
"the copy room" or "David" keep naming one entity each."""

ROOM_NOUNS = ("lab", "studio", "lounge", "storage", "closet", "workshop", "library", "lobby")
ITEMS = (
    "pen",
    "pencil",
    "cup",
    "notebook",
    "folder",
    "bottle",
    "plate",
    "bowl",
    "phone",
    "charger",
    "bag",
    "keyboard",
    "marker",
    "tape",
    "ball",
    "key",
    "jar",
    "battery",
    "cable",
    "glove",
    "hat",
    "towel",
    "spoon",
    "sponge",
)
RECEPTACLES = ("crate", "basket", "bucket", "tray")
LOCKABLE = ("cabinet", "drawer", "locker")  # openable receptacles
SURFACES = ("shelf", "bench", "counter", "stand")
FIXTURES = ("chair", "plant", "couch", "whiteboard", "clock", "poster", "monitor", "lamp")
COLOURS = ("red", "blue", "yellow", "white", "black", "orange", "purple", "grey")
PEOPLE = (
    "alice",
    "carol",
    "erin",
    "frank",
    "grace",
    "henry",
    "ivan",
    "julia",
    "kevin",
    "laura",
    "maria",
    "nora",
    "oscar",
    "paul",
    "quinn",
    "rosa",
    "sam",
    "tina",
    "victor",
    "wendy",
    "yara",
    "zoe",
)
