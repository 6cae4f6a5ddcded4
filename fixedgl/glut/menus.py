"""Menus, kept as data: they are never shown, so their callbacks are not called."""

from __future__ import annotations

from typing import Any

from fixedgl.glut import GLUTError
from fixedgl.glut.session import STATE, Menu, MenuEntry, as_text, check_callable, require_init, require_window


def glutCreateMenu(function: Any) -> int:
    require_init("glutCreateMenu")
    menu = Menu(STATE.next_menu_id, check_callable("glutCreateMenu", function))
    STATE.next_menu_id += 1
    STATE.menus[menu.id] = menu
    STATE.current_menu = menu
    return menu.id


def require_menu(name: str) -> Menu:
    require_init(name)
    if STATE.current_menu is None:
        raise GLUTError(f"Function <{name}> called with no current menu defined.")
    return STATE.current_menu


def glutDestroyMenu(menu: int) -> None:
    require_init("glutDestroyMenu")
    found = STATE.menus.pop(int(menu), None)
    if found is not None and found.destroy is not None:
        saved, STATE.current_menu = STATE.current_menu, found
        found.destroy()
        STATE.current_menu = saved
    if found is not None and STATE.current_menu is found:
        STATE.current_menu = None
    for window in STATE.windows.values():
        window.menus = {b: m for b, m in window.menus.items() if m != int(menu)}


def glutGetMenu() -> int:
    require_init("glutGetMenu")
    return STATE.current_menu.id if STATE.current_menu is not None else 0


def glutSetMenu(menu: int) -> None:
    require_init("glutSetMenu")
    found = STATE.menus.get(int(menu))
    if found is not None:
        STATE.current_menu = found


def glutAddMenuEntry(label: str | bytes, value: int) -> None:
    require_menu("glutAddMenuEntry").entries.append(MenuEntry(as_text(label), int(value)))


def glutAddSubMenu(label: str | bytes, submenu: int) -> None:
    menu = require_menu("glutAddSubMenu")
    if int(submenu) not in STATE.menus:
        raise GLUTError(f"Function <glutAddSubMenu> called with invalid submenu {submenu}.")
    menu.entries.append(MenuEntry(as_text(label), int(submenu), submenu=True))


def _entry(name: str, item: int) -> tuple[Menu, int]:
    menu = require_menu(name)
    index = int(item) - 1
    if not 0 <= index < len(menu.entries):
        raise GLUTError(f"Function <{name}> called with invalid menu item {item}.")
    return menu, index


def glutChangeToMenuEntry(item: int, label: str | bytes, value: int) -> None:
    menu, index = _entry("glutChangeToMenuEntry", item)
    menu.entries[index] = MenuEntry(as_text(label), int(value))


def glutChangeToSubMenu(item: int, label: str | bytes, submenu: int) -> None:
    menu, index = _entry("glutChangeToSubMenu", item)
    menu.entries[index] = MenuEntry(as_text(label), int(submenu), submenu=True)


def glutRemoveMenuItem(item: int) -> None:
    menu, index = _entry("glutRemoveMenuItem", item)
    del menu.entries[index]


def glutAttachMenu(button: int) -> None:
    window = require_window("glutAttachMenu")
    menu = require_menu("glutAttachMenu")
    window.menus[int(button)] = menu.id


def glutDetachMenu(button: int) -> None:
    require_window("glutDetachMenu").menus.pop(int(button), None)


def glutSetMenuFont(menu: int, font: Any) -> None:
    require_init("glutSetMenuFont")
    found = STATE.menus.get(int(menu))
    if found is not None:
        found.font = font


def glutSetMenuData(data: Any) -> None:
    require_menu("glutSetMenuData").user_data = data


def glutGetMenuData() -> Any:
    return require_menu("glutGetMenuData").user_data


def glutMenuDestroyFunc(function: Any) -> None:
    """The current menu's destroy callback (kept; menus are destroyed only by glutDestroyMenu)."""
    require_menu("glutMenuDestroyFunc").destroy = check_callable("glutMenuDestroyFunc", function)


__all__ = [name for name in dir() if name.startswith("glut")]
